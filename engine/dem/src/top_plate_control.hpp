#pragma once
// The top plate's controller (paper, Method and Fig. 1a): the one place that decides how the top
// plate moves, through consolidation and shear.
//
//   normal (y)  consolidation: descends at the compression speed until the gouge pushes back
//               with the full load, then is free under that load, through the rest of
//               consolidation and the whole shear (the servo of the paper's "constant confining
//               stress": the plate's position follows from the load, not the other way round);
//   shear (x)   held until the shear; then moved at the shear velocity (displacement control, as
//               the paper) or, with a drive stiffness, free and pulled by a spring whose far end
//               moves at that velocity (spring-slider loading).
//
// The load is applied_load() (layer_params.hpp). The controller runs inside every World step
// (BodyController); the mode changes happen between steps, called by the layer's phases.
#include "gsx/dem/layer_params.hpp"
#include "gsx/dem/rigid_body.hpp"

namespace gsx::dem::detail {

struct LayerState;  // layer_state.hpp (World: rigid_body.hpp)

// Installs the controller on the top plate of `world`, the layer's (at pack and at checkpoint
// load); it reads the load, phase and shear parameters from `state` at every step.
void install_top_plate_control(const LayerState& state, World& world);

// Consolidation starts: the plate descends at `speed`, held in x.
void begin_descent(RigidBody& plate, double speed);
// True once the gouge pushes the descending plate with at least the load.
bool gouge_carries_load(const LayerState& state, const RigidBody& plate);
// From the next step on the plate is free in y under the load (from rest).
void release_under_load(const LayerState& state, RigidBody& plate);
// The shear starts: the plate moves at the shear velocity, or is left to the drive spring.
void begin_drive(RigidBody& plate, const ShearParams& shear);

}  // namespace gsx::dem::detail
