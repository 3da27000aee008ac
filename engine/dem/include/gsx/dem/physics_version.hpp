#pragma once
// The engine's physics version: raised by every change that alters its results for the same
// input (the packing, the contact law, an order of summation...). The pipeline puts it into every
// stage key, so a workdir's stages computed by an older engine are recomputed, never mixed with
// results of the new one. Changes that keep every bit (speed, output, messages) leave it alone.
namespace gsx::dem {

// 1: the first engine. 2: packing in cell order; the contact law in vectorised batches;
// consolidation's kinetic-energy criterion without rattlers. 3: mu is the paper's tau / sigma
// (force_ratio beside it), porosity between the plates' contact surfaces.
inline constexpr int kPhysicsVersion = 3;

}  // namespace gsx::dem
