#pragma once
// Test doubles for the stage kinds: no physics, deterministic numbers derived from each stage's
// key, written through the same StageContext as the real kinds, with a shear kind that takes
// time, checkpoints and resumes. They let the integration tests exercise the executor, resume,
// kill -9 and the store in seconds. Environment knobs:
//   GSX_SYNTHETIC_FAIL=<kind>        that kind fails for runs at a confining stress of 2 MPa
//   GSX_SYNTHETIC_FAIL_ONCE=<kind>   that kind fails on its first attempt only
//   GSX_SYNTHETIC_CHUNK_MS=<ms>      wall time per chunk of 10 shear rows (default 15)
#include "stages/stage_kinds.hpp"

namespace gsx::testing {

void register_synthetic_stages(stages::StageKindRegistry& registry);

}  // namespace gsx::testing
