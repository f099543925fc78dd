// Minimal MJCF scene for asset tests: ground plane (table friction) + asset fragments, compiled
// with MuJoCo from a temporary file. Independent of sim/'s scene composer on purpose, so the
// assets are tested on their own.
#ifndef FORESIGHT_TESTS_ASSETS_TEST_SCENE_H_
#define FORESIGHT_TESTS_ASSETS_TEST_SCENE_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/scene_xml.h"

namespace foresight::sim::testing {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Scene text: compiler angle=radian, timestep 0.002 s, the given integrator, a ground plane at
// z = 0, then every fragment's sections.
std::string MinimalSceneXml(const std::vector<XmlFragment>& fragments,
                            const std::string& integrator = "Euler");

// Compiles `xml`; on failure returns null and puts MuJoCo's message into *error. Compiler
// warnings (MuJoCo puts them in the error buffer of a successful load) go to *error too.
ModelPtr CompileXml(const std::string& xml, std::string* error);

// Total number of MuJoCo runtime warnings raised so far in `d`.
int WarningCount(const mjData* d);

// Id of the body named `name`, or -1.
int BodyId(const mjModel* m, const std::string& name);

// True when body `body` is `root` or a descendant of it.
bool IsUnder(const mjModel* m, int body, int root);

}  // namespace foresight::sim::testing

#endif  // FORESIGHT_TESTS_ASSETS_TEST_SCENE_H_
