-- The time series holds the whole sample of the layer (pipeline/layer/time_series.hpp), the same
-- rows `gsx simulate` writes: the phase, the driver, the forces on the top plate, its velocity.
ALTER TABLE time_series ADD COLUMN phase TEXT;               -- compressing, settling, shearing
ALTER TABLE time_series ADD COLUMN drive_displacement REAL;  -- m, the driver in x since shear began
ALTER TABLE time_series ADD COLUMN shear_force REAL;         -- N, gouge on the top plate (-F_x)
ALTER TABLE time_series ADD COLUMN normal_force REAL;        -- N, gouge on the top plate (F_y)
ALTER TABLE time_series ADD COLUMN plate_velocity_x REAL;    -- m/s, top plate
ALTER TABLE time_series ADD COLUMN plate_velocity_y REAL;    -- m/s, top plate
