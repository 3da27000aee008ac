-- Physics version 3: mu is the paper's friction, shear stress over the applied confining stress
-- (tau / sigma); the measured force ratio F_x / F_y of the top plate is kept beside it (the two
-- differ during slips). Porosity is taken between the plates' contact surfaces.
ALTER TABLE time_series ADD COLUMN force_ratio REAL;  -- shear_force / normal_force on the top plate
