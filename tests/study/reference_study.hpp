#pragma once
// The reference study, solved once per test binary: its inputs, the CLIK motion and the affine
// loads of the fast path.
#include "hdmm/io/study_config.hpp"
#include "hdmm/study/payload_study.hpp"
#include "reference_machine.hpp"

namespace hdmm::test {

struct ReferenceStudy {
  io::StudyInputs in = io::loadStudy(referenceConfigPath(), {.trajectory = true, .emla = true});
  IkResult motion = solveInverseKinematics(in.model, *in.trajectory, in.ik);
  study::AffineLoads loads = study::affineLoads(in.model, motion);
};

inline const ReferenceStudy& referenceStudy() {
  static const ReferenceStudy r;
  return r;
}

}  // namespace hdmm::test
