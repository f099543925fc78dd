#include "tests/assets/test_scene.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace foresight::sim::testing {

std::string MinimalSceneXml(const std::vector<XmlFragment>& fragments,
                            const std::string& integrator) {
  std::string assets, defaults, world, contacts, equality, sensors;
  for (const XmlFragment& f : fragments) {
    assets += f.assets;
    defaults += f.defaults;
    world += f.worldbody;
    contacts += f.contacts;
    equality += f.equality;
    sensors += f.sensors;
  }
  return "<mujoco model=\"asset_test\">\n"
         "<compiler angle=\"radian\" autolimits=\"true\"/>\n"
         "<option timestep=\"0.002\" integrator=\"" +
         integrator +
         "\"/>\n"
         "<size nconmax=\"300\" njmax=\"1000\"/>\n"
         "<default>\n" +
         defaults +
         "</default>\n"
         "<asset>\n" +
         assets +
         "</asset>\n"
         "<worldbody>\n"
         "<geom name=\"ground\" type=\"plane\" size=\"2 2 0.1\" friction=\"0.6 0.005 0.0001\"/>\n"
         "<light pos=\"0 0 3\" dir=\"0 0 -1\"/>\n" +
         world +
         "</worldbody>\n"
         "<contact>\n" +
         contacts +
         "</contact>\n"
         "<equality>\n" +
         equality +
         "</equality>\n"
         "<sensor>\n" +
         sensors +
         "</sensor>\n"
         "</mujoco>\n";
}

ModelPtr CompileXml(const std::string& xml, std::string* error) {
  char path[] = "/tmp/foresight_asset_test_XXXXXX.xml";
  const int fd = mkstemps(path, 4);
  if (fd < 0) {
    *error = "mkstemps failed";
    return nullptr;
  }
  close(fd);
  {
    std::ofstream out(path);
    out << xml;
  }
  char err[2000] = "";
  mjModel* m = mj_loadXML(path, nullptr, err, sizeof(err));
  std::remove(path);
  *error = err;
  return ModelPtr(m);
}

int WarningCount(const mjData* d) {
  int n = 0;
  for (int i = 0; i < mjNWARNING; ++i) n += d->warning[i].number;
  return n;
}

int BodyId(const mjModel* m, const std::string& name) {
  return mj_name2id(m, mjOBJ_BODY, name.c_str());
}

bool IsUnder(const mjModel* m, int body, int root) {
  while (body > 0) {
    if (body == root) return true;
    body = m->body_parentid[body];
  }
  return body == root;
}

}  // namespace foresight::sim::testing
