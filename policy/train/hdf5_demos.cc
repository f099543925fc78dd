// LoadHdf5Demos: LIBERO-layout HDF5 through the HDF5 C API.
#include <hdf5.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/error.h"
#include "core/hdf5_lock.h"
#include "policy/train/demo_source.h"

namespace foresight::train {

namespace {

class H5File {
 public:
  explicit H5File(const std::string& path) : path_(path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    id_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    FS_CHECK(id_ >= 0, path, ": cannot open as HDF5");
  }
  ~H5File() {
    if (id_ >= 0) H5Fclose(id_);
  }
  hid_t id() const { return id_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  hid_t id_ = -1;
};

bool Exists(hid_t loc, const std::string& name) {
  return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0;
}

// Reads a dataset converted to T; returns its dims.
template <typename T>
std::vector<hsize_t> ReadDataset(const H5File& f, const std::string& name, hid_t mem_type,
                                 std::vector<T>& out) {
  FS_CHECK(Exists(f.id(), name), f.path(), ": dataset '", name, "' is missing");
  hid_t ds = H5Dopen2(f.id(), name.c_str(), H5P_DEFAULT);
  FS_CHECK(ds >= 0, f.path(), ": cannot open dataset '", name, "'");
  hid_t space = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(std::max(rank, 0));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  hsize_t n = 1;
  for (auto d : dims) n *= d;
  out.resize(n);
  const herr_t st = n == 0 ? 0 : H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Sclose(space);
  H5Dclose(ds);
  FS_CHECK(st >= 0, f.path(), ": cannot read dataset '", name, "'");
  return dims;
}

// A string attribute of object `obj_name`, or "" when absent.
std::string ReadStringAttr(const H5File& f, const std::string& obj_name, const std::string& attr) {
  if (obj_name != "/" && !Exists(f.id(), obj_name)) return "";
  if (H5Aexists_by_name(f.id(), obj_name.c_str(), attr.c_str(), H5P_DEFAULT) <= 0) return "";
  hid_t a = H5Aopen_by_name(f.id(), obj_name.c_str(), attr.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return "";
  hid_t type = H5Aget_type(a);
  std::string out;
  if (H5Tget_class(type) == H5T_STRING) {
    if (H5Tis_variable_str(type) > 0) {
      hid_t mem = H5Tcopy(H5T_C_S1);
      H5Tset_size(mem, H5T_VARIABLE);
      char* s = nullptr;
      if (H5Aread(a, mem, &s) >= 0 && s != nullptr) {
        out = s;
        H5free_memory(s);
      }
      H5Tclose(mem);
    } else {
      const size_t size = H5Tget_size(type);
      std::vector<char> buf(size + 1, '\0');
      hid_t mem = H5Tcopy(H5T_C_S1);
      H5Tset_size(mem, size + 1);
      if (H5Aread(a, mem, buf.data()) >= 0) out = std::string(buf.data());
      H5Tclose(mem);
    }
  }
  H5Tclose(type);
  H5Aclose(a);
  return out;
}

herr_t CollectDemo(hid_t, const char* name, const H5L_info_t*, void* data) {
  auto* names = static_cast<std::vector<std::string>*>(data);
  if (std::strncmp(name, "demo_", 5) == 0) names->push_back(name);
  return 0;
}

std::string Instruction(const H5File& f) {
  for (const char* obj : {"data", "/"}) {
    std::string s = ReadStringAttr(f, obj, "language_instruction");
    if (!s.empty()) return s;
  }
  for (const char* obj : {"data", "/"}) {
    const std::string info = ReadStringAttr(f, obj, "problem_info");
    if (info.empty()) continue;
    try {
      auto j = nlohmann::json::parse(info);
      if (j.contains("language_instruction")) return j["language_instruction"].get<std::string>();
    } catch (const std::exception&) {
    }
  }
  throw Error(StrCat(f.path(),
                     ": no language instruction (attribute 'language_instruction' or "
                     "problem_info.language_instruction on data/ or /)"));
}

std::vector<ImageU8> ReadImages(const H5File& f, const std::string& name, bool flip, int frames) {
  std::vector<std::uint8_t> raw;
  auto dims = ReadDataset(f, name, H5T_NATIVE_UINT8, raw);
  FS_CHECK(dims.size() == 4 && dims[3] == 3, f.path(), ": dataset '", name,
           "' must be N x H x W x 3 uint8");
  FS_CHECK(static_cast<int>(dims[0]) == frames, f.path(), ": dataset '", name, "' has ", dims[0],
           " frames, actions have ", frames);
  const int h = static_cast<int>(dims[1]), w = static_cast<int>(dims[2]);
  const size_t frame_bytes = static_cast<size_t>(h) * w * 3, row = static_cast<size_t>(w) * 3;
  std::vector<ImageU8> out(frames);
  for (int t = 0; t < frames; ++t) {
    ImageU8& im = out[t];
    im.width = w;
    im.height = h;
    im.channels = 3;
    im.pixels.resize(frame_bytes);
    const std::uint8_t* src = raw.data() + t * frame_bytes;
    if (!flip) {
      std::memcpy(im.pixels.data(), src, frame_bytes);
    } else {
      for (int y = 0; y < h; ++y) std::memcpy(&im.pixels[y * row], src + (h - 1 - y) * row, row);
    }
  }
  return out;
}

std::vector<double> ReadMatrix(const H5File& f, const std::string& name, int rows, int cols) {
  std::vector<double> v;
  auto dims = ReadDataset(f, name, H5T_NATIVE_DOUBLE, v);
  FS_CHECK(
      dims.size() == 2 && static_cast<int>(dims[0]) == rows && static_cast<int>(dims[1]) == cols,
      f.path(), ": dataset '", name, "' must be ", rows, " x ", cols);
  return v;
}

std::vector<DemoEpisode> ReadFile(const std::string& path, int max_episodes) {
  std::lock_guard<std::mutex> lock(Hdf5Mutex());
  H5File f(path);
  FS_CHECK(Exists(f.id(), "data"), path, ": group 'data' is missing");
  std::vector<std::string> names;
  hid_t data = H5Gopen2(f.id(), "data", H5P_DEFAULT);
  H5Literate(data, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, CollectDemo, &names);
  H5Gclose(data);
  FS_CHECK(!names.empty(), path, ": no data/demo_<i> groups");
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return std::stoi(a.substr(5)) < std::stoi(b.substr(5));
  });
  if (max_episodes > 0 && static_cast<int>(names.size()) > max_episodes) names.resize(max_episodes);
  const std::string instruction = Instruction(f);
  const bool flip = ReadStringAttr(f, "data", "image_origin") == "bottom";
  std::string stem = std::filesystem::path(path).stem().string();
  if (stem.size() > 5 && stem.compare(stem.size() - 5, 5, "_demo") == 0)
    stem.resize(stem.size() - 5);
  std::vector<DemoEpisode> out;
  for (const auto& n : names) {
    const std::string g = "data/" + n;
    DemoEpisode e;
    e.task = stem;
    e.instruction = instruction;
    std::vector<double> act;
    auto adims = ReadDataset(f, g + "/actions", H5T_NATIVE_DOUBLE, act);
    FS_CHECK(adims.size() == 2 && adims[1] == 7 && adims[0] > 0, path, ": dataset '", g,
             "/actions' must be N x 7 with N > 0");
    const int frames = static_cast<int>(adims[0]);
    e.actions.resize(frames);
    for (int t = 0; t < frames; ++t)
      for (int j = 0; j < 7; ++j) e.actions[t][j] = act[t * 7 + j];
    const auto pos = ReadMatrix(f, g + "/obs/ee_pos", frames, 3);
    const auto ori = ReadMatrix(f, g + "/obs/ee_ori", frames, 3);
    const auto grip = ReadMatrix(f, g + "/obs/gripper_states", frames, 2);
    e.proprio.resize(frames);
    for (int t = 0; t < frames; ++t) {
      for (int j = 0; j < 3; ++j) e.proprio[t][j] = pos[t * 3 + j];
      for (int j = 0; j < 3; ++j) e.proprio[t][3 + j] = ori[t * 3 + j];
      for (int j = 0; j < 2; ++j) e.proprio[t][6 + j] = grip[t * 2 + j];
    }
    e.agentview = ReadImages(f, g + "/obs/agentview_rgb", flip, frames);
    e.wrist = ReadImages(f, g + "/obs/eye_in_hand_rgb", flip, frames);
    if (Exists(f.id(), g + "/perturbed")) {
      ReadDataset(f, g + "/perturbed", H5T_NATIVE_UINT8, e.perturbed);
      FS_CHECK(static_cast<int>(e.perturbed.size()) == frames, path, ": dataset '", g,
               "/perturbed' has ", e.perturbed.size(), " entries, actions have ", frames);
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace

std::unique_ptr<DemoSource> LoadHdf5Demos(const std::vector<std::string>& files,
                                          int max_episodes_per_file, int threads) {
  FS_CHECK(!files.empty(), "no demonstration files to load");
  std::vector<std::vector<DemoEpisode>> per_file(files.size());
  std::vector<std::string> errors(files.size());
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < files.size();) {
      try {
        per_file[i] = ReadFile(files[i], max_episodes_per_file);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < std::max(1, threads); ++i) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  for (const auto& e : errors) FS_CHECK(e.empty(), e);
  std::vector<DemoEpisode> all;
  for (auto& v : per_file)
    for (auto& e : v) all.push_back(std::move(e));
  return std::make_unique<InMemoryDemoSource>(std::move(all));
}

}  // namespace foresight::train
