// Process-wide MuJoCo error and warning handlers.
//
// MuJoCo 2.2's mju_error() calls mju_user_error and, if that returns, continues with corrupt
// state (without a handler it exits the process). InstallMujocoHandlers() installs a handler that
// throws foresight::Error instead (x86-64 builds of libmujoco carry unwind tables, so the
// exception propagates through MuJoCo's C frames), and a warning handler that counts warnings
// and logs the first few to stderr. Model and Env call it; it is idempotent and thread-safe.
// After a thrown MuJoCo error the mjData involved must be reset before reuse (Env does this).
#ifndef FORESIGHT_SIM_MUJOCO_ERRORS_H_
#define FORESIGHT_SIM_MUJOCO_ERRORS_H_

#include <cstdint>
#include <string>

namespace foresight::sim {

void InstallMujocoHandlers();

// Number of MuJoCo warnings reported through mju_warning since the process started. MuJoCo
// reports each warning kind once per mjData until it is reset (d->warning[i].number counts
// every occurrence; Env checks those).
std::int64_t MujocoWarningCount();

// The text of the most recent warning ("" if none).
std::string LastMujocoWarning();

}  // namespace foresight::sim

#endif  // FORESIGHT_SIM_MUJOCO_ERRORS_H_
