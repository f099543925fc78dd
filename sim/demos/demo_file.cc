#include "sim/demos/demo_file.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>

#include "core/error.h"
#include "core/hdf5_lock.h"

namespace foresight::sim {
namespace {

// HDF5 prints its own error stack by default; we report through foresight::Error instead.
void SilenceHdf5() {
  static const bool once = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)once;
}

void WriteStringAttr(hid_t obj, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<size_t>(1, value.size()));
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  FS_CHECK(attr >= 0, "HDF5: cannot create attribute ", name);
  const std::string v = value.empty() ? std::string(1, '\0') : value;
  H5Awrite(attr, type, v.data());
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

void WriteIntAttr(hid_t obj, const char* name, long long value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(obj, name, H5T_NATIVE_LLONG, space, H5P_DEFAULT, H5P_DEFAULT);
  FS_CHECK(attr >= 0, "HDF5: cannot create attribute ", name);
  H5Awrite(attr, H5T_NATIVE_LLONG, &value);
  H5Aclose(attr);
  H5Sclose(space);
}

bool ReadStringAttr(hid_t obj, const char* name, std::string* out) {
  if (H5Aexists(obj, name) <= 0) return false;
  const hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attr);
  const size_t n = H5Tget_size(type);
  std::string buf(n, '\0');
  const hid_t mem = H5Tcopy(H5T_C_S1);
  H5Tset_size(mem, n);
  H5Tset_strpad(mem, H5T_STR_NULLPAD);
  const herr_t st = H5Aread(attr, mem, buf.data());
  H5Tclose(mem);
  H5Tclose(type);
  H5Aclose(attr);
  if (st < 0) return false;
  buf.erase(std::find(buf.begin(), buf.end(), '\0'), buf.end());
  *out = buf;
  return true;
}

bool ReadIntAttr(hid_t obj, const char* name, long long* out) {
  if (H5Aexists(obj, name) <= 0) return false;
  const hid_t attr = H5Aopen(obj, name, H5P_DEFAULT);
  const herr_t st = H5Aread(attr, H5T_NATIVE_LLONG, out);
  H5Aclose(attr);
  return st >= 0;
}

// Writes an N x dims dataset; images are chunked per frame and gzip-compressed.
void WriteDataset(hid_t group, const char* name, hid_t mem_type, hid_t file_type,
                  const std::vector<hsize_t>& dims, const void* data, bool compress) {
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (compress && total > 0) {
    std::vector<hsize_t> chunk = dims;
    chunk[0] = 1;
    H5Pset_chunk(plist, static_cast<int>(chunk.size()), chunk.data());
    H5Pset_deflate(plist, 4);
  }
  const hid_t ds = H5Dcreate2(group, name, file_type, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  FS_CHECK(ds >= 0, "HDF5: cannot create dataset ", name);
  if (total > 0) {
    FS_CHECK(H5Dwrite(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0,
             "HDF5: cannot write dataset ", name);
  }
  H5Dclose(ds);
  H5Pclose(plist);
  H5Sclose(space);
}

// Reads a dataset of `mem_type` elements; checks its rank and the leading dimension.
template <typename T>
std::vector<T> ReadDataset(hid_t group, const std::string& where, const char* name, hid_t mem_type,
                           int rank, std::vector<hsize_t>* dims_out) {
  FS_CHECK(H5Lexists(group, name, H5P_DEFAULT) > 0, where, ": missing dataset '", name, "'");
  const hid_t ds = H5Dopen2(group, name, H5P_DEFAULT);
  FS_CHECK(ds >= 0, where, ": cannot open dataset '", name, "'");
  const hid_t space = H5Dget_space(ds);
  const int r = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(std::max(r, 0));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  if (r != rank) {
    H5Dclose(ds);
    FS_CHECK(false, where, ": dataset '", name, "' has rank ", r, ", expected ", rank);
  }
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  std::vector<T> out(total);
  if (total > 0) {
    const herr_t st = H5Dread(ds, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
    H5Dclose(ds);
    FS_CHECK(st >= 0, where, ": cannot read dataset '", name, "' (corrupt file?)");
  } else {
    H5Dclose(ds);
  }
  if (dims_out) *dims_out = dims;
  return out;
}

hsize_t U(int v) { return static_cast<hsize_t>(v); }

}  // namespace

bool DemoEpisode::operator==(const DemoEpisode& o) const {
  return num_samples == o.num_samples && init_index == o.init_index && image_size == o.image_size &&
         agentview_rgb == o.agentview_rgb && eye_in_hand_rgb == o.eye_in_hand_rgb &&
         ee_pos == o.ee_pos && ee_ori == o.ee_ori && gripper_states == o.gripper_states &&
         joint_states == o.joint_states && actions == o.actions && state_dim == o.state_dim &&
         states == o.states && rewards == o.rewards && dones == o.dones && perturbed == o.perturbed;
}

bool DemoFileInfo::operator==(const DemoFileInfo& o) const {
  return language_instruction == o.language_instruction && suite == o.suite &&
         task_id == o.task_id && task_index == o.task_index && arena == o.arena &&
         image_size == o.image_size && control_hz == o.control_hz && init_stream == o.init_stream &&
         git_revision == o.git_revision && env_args == o.env_args;
}

DemoFileWriter::DemoFileWriter(const std::string& path, const DemoFileInfo& info)
    : path_(path), tmp_(path + ".tmp") {
  const std::lock_guard<std::mutex> lock(Hdf5Mutex());
  SilenceHdf5();
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  file_ = H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  FS_CHECK(file_ >= 0, tmp_, ": cannot create HDF5 file");
  data_ = H5Gcreate2(file_, "data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  FS_CHECK(data_ >= 0, tmp_, ": cannot create group /data");
  WriteStringAttr(data_, "language_instruction", info.language_instruction);
  WriteStringAttr(data_, "suite", info.suite);
  WriteStringAttr(data_, "task_id", info.task_id);
  WriteIntAttr(data_, "task_index", info.task_index);
  WriteStringAttr(data_, "arena", info.arena);
  WriteIntAttr(data_, "image_size", info.image_size);
  WriteIntAttr(data_, "control_hz", info.control_hz);
  WriteStringAttr(data_, "init_stream", info.init_stream);
  WriteStringAttr(data_, "git_revision", info.git_revision);
  WriteStringAttr(data_, "env_args", info.env_args);
}

DemoFileWriter::~DemoFileWriter() {
  const std::lock_guard<std::mutex> lock(Hdf5Mutex());
  if (data_ >= 0) H5Gclose(data_);
  if (file_ >= 0) H5Fclose(file_);
  if (!finished_) {
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
}

void DemoFileWriter::Append(const DemoEpisode& e) {
  const std::lock_guard<std::mutex> lock(Hdf5Mutex());
  FS_CHECK(!finished_, path_, ": Append after Finish");
  const int n = e.num_samples;
  const size_t img = static_cast<size_t>(n) * e.image_size * e.image_size * 3;
  FS_CHECK(
      e.agentview_rgb.size() == img && e.eye_in_hand_rgb.size() == img &&
          e.ee_pos.size() == 3u * n && e.ee_ori.size() == 3u * n &&
          e.gripper_states.size() == 2u * n && e.joint_states.size() == 7u * n &&
          e.actions.size() == 7u * n && e.states.size() == static_cast<size_t>(n) * e.state_dim &&
          e.rewards.size() == static_cast<size_t>(n) && e.dones.size() == static_cast<size_t>(n) &&
          (e.perturbed.empty() || e.perturbed.size() == static_cast<size_t>(n)),
      path_, ": demo arrays do not match num_samples ", n);
  const std::string name = "demo_" + std::to_string(count_);
  const hid_t g = H5Gcreate2(data_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  FS_CHECK(g >= 0, tmp_, ": cannot create group ", name);
  WriteIntAttr(g, "num_samples", n);
  WriteIntAttr(g, "init_index", e.init_index);
  const hid_t obs = H5Gcreate2(g, "obs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t s = U(e.image_size);
  WriteDataset(obs, "agentview_rgb", H5T_NATIVE_UINT8, H5T_STD_U8LE, {U(n), s, s, 3},
               e.agentview_rgb.data(), true);
  WriteDataset(obs, "eye_in_hand_rgb", H5T_NATIVE_UINT8, H5T_STD_U8LE, {U(n), s, s, 3},
               e.eye_in_hand_rgb.data(), true);
  WriteDataset(obs, "ee_pos", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {U(n), 3}, e.ee_pos.data(), false);
  WriteDataset(obs, "ee_ori", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {U(n), 3}, e.ee_ori.data(), false);
  WriteDataset(obs, "gripper_states", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {U(n), 2},
               e.gripper_states.data(), false);
  WriteDataset(obs, "joint_states", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {U(n), 7},
               e.joint_states.data(), false);
  H5Gclose(obs);
  WriteDataset(g, "actions", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {U(n), 7}, e.actions.data(), false);
  WriteDataset(g, "states", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {U(n), U(e.state_dim)},
               e.states.data(), false);
  WriteDataset(g, "rewards", H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, {U(n)}, e.rewards.data(), false);
  WriteDataset(g, "dones", H5T_NATIVE_UINT8, H5T_STD_U8LE, {U(n)}, e.dones.data(), false);
  if (!e.perturbed.empty()) {
    WriteDataset(g, "perturbed", H5T_NATIVE_UINT8, H5T_STD_U8LE, {U(n)}, e.perturbed.data(), false);
  }
  H5Gclose(g);
  ++count_;
  total_ += n;
}

void DemoFileWriter::Finish() {
  const std::lock_guard<std::mutex> lock(Hdf5Mutex());
  FS_CHECK(!finished_, path_, ": Finish called twice");
  WriteIntAttr(data_, "total", total_);
  WriteIntAttr(data_, "num_demos", count_);
  WriteIntAttr(data_, "complete", 1);  // last: marks the file valid
  H5Gclose(data_);
  data_ = -1;
  FS_CHECK(H5Fclose(file_) >= 0, tmp_, ": HDF5 close failed");
  file_ = -1;
  std::filesystem::rename(tmp_, path_);
  finished_ = true;
}

void WriteDemoFile(const std::string& path, const DemoFileInfo& info,
                   const std::vector<DemoEpisode>& demos) {
  DemoFileWriter w(path, info);
  for (const auto& d : demos) w.Append(d);
  w.Finish();
}

DemoReader::DemoReader(const std::string& path) : path_(path) {
  const std::lock_guard<std::mutex> lock(Hdf5Mutex());
  SilenceHdf5();
  FS_CHECK(std::filesystem::exists(path), path, ": demo file not found");
  FS_CHECK(H5Fis_hdf5(path.c_str()) > 0, path, ": not an HDF5 file (corrupt or truncated?)");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  FS_CHECK(file_ >= 0, path, ": cannot open HDF5 file (corrupt?)");
  if (H5Lexists(file_, "data", H5P_DEFAULT) <= 0) {
    H5Fclose(file_);
    file_ = -1;
    FS_CHECK(false, path, ": no /data group (not a demo file)");
  }
  const hid_t data = H5Gopen2(file_, "data", H5P_DEFAULT);
  long long complete = 0, num = 0, v = 0;
  const bool ok = ReadIntAttr(data, "complete", &complete) && complete == 1 &&
                  ReadIntAttr(data, "num_demos", &num);
  if (!ok) {
    H5Gclose(data);
    H5Fclose(file_);
    file_ = -1;
    FS_CHECK(false, path, ": incomplete demo file (no 'complete' attribute on /data)");
  }
  ReadStringAttr(data, "language_instruction", &info_.language_instruction);
  ReadStringAttr(data, "suite", &info_.suite);
  ReadStringAttr(data, "task_id", &info_.task_id);
  if (ReadIntAttr(data, "task_index", &v)) info_.task_index = static_cast<int>(v);
  ReadStringAttr(data, "arena", &info_.arena);
  if (ReadIntAttr(data, "image_size", &v)) info_.image_size = static_cast<int>(v);
  if (ReadIntAttr(data, "control_hz", &v)) info_.control_hz = static_cast<int>(v);
  ReadStringAttr(data, "init_stream", &info_.init_stream);
  ReadStringAttr(data, "git_revision", &info_.git_revision);
  ReadStringAttr(data, "env_args", &info_.env_args);
  for (long long i = 0; i < num; ++i) {
    const std::string name = "demo_" + std::to_string(i);
    if (H5Lexists(data, name.c_str(), H5P_DEFAULT) <= 0) {
      H5Gclose(data);
      H5Fclose(file_);
      file_ = -1;
      FS_CHECK(false, path, ": num_demos is ", num, " but ", name, " is missing");
    }
    demos_.push_back(name);
  }
  H5Gclose(data);
}

DemoReader::~DemoReader() {
  const std::lock_guard<std::mutex> lock(Hdf5Mutex());
  if (file_ >= 0) H5Fclose(file_);
}

DemoEpisode DemoReader::Read(const std::string& demo) const {
  const std::lock_guard<std::mutex> lock(Hdf5Mutex());
  FS_CHECK(std::find(demos_.begin(), demos_.end(), demo) != demos_.end(), path_,
           ": no demo named '", demo, "'");
  const std::string where = path_ + ":/data/" + demo;
  const hid_t g = H5Gopen2(file_, ("data/" + demo).c_str(), H5P_DEFAULT);
  FS_CHECK(g >= 0, where, ": cannot open group");
  DemoEpisode e;
  long long v = 0;
  try {
    FS_CHECK(ReadIntAttr(g, "num_samples", &v), where, ": missing attribute num_samples");
    e.num_samples = static_cast<int>(v);
    if (ReadIntAttr(g, "init_index", &v)) e.init_index = static_cast<int>(v);
    FS_CHECK(H5Lexists(g, "obs", H5P_DEFAULT) > 0, where, ": missing group obs");
    const hid_t obs = H5Gopen2(g, "obs", H5P_DEFAULT);
    std::vector<hsize_t> dims;
    e.agentview_rgb =
        ReadDataset<std::uint8_t>(obs, where, "agentview_rgb", H5T_NATIVE_UINT8, 4, &dims);
    e.image_size = static_cast<int>(dims[1]);
    e.eye_in_hand_rgb =
        ReadDataset<std::uint8_t>(obs, where, "eye_in_hand_rgb", H5T_NATIVE_UINT8, 4, nullptr);
    e.ee_pos = ReadDataset<double>(obs, where, "ee_pos", H5T_NATIVE_DOUBLE, 2, nullptr);
    e.ee_ori = ReadDataset<double>(obs, where, "ee_ori", H5T_NATIVE_DOUBLE, 2, nullptr);
    e.gripper_states =
        ReadDataset<double>(obs, where, "gripper_states", H5T_NATIVE_DOUBLE, 2, nullptr);
    e.joint_states = ReadDataset<double>(obs, where, "joint_states", H5T_NATIVE_DOUBLE, 2, nullptr);
    H5Gclose(obs);
    e.actions = ReadDataset<double>(g, where, "actions", H5T_NATIVE_DOUBLE, 2, nullptr);
    e.states = ReadDataset<double>(g, where, "states", H5T_NATIVE_DOUBLE, 2, &dims);
    e.state_dim = static_cast<int>(dims[1]);
    e.rewards = ReadDataset<double>(g, where, "rewards", H5T_NATIVE_DOUBLE, 1, nullptr);
    e.dones = ReadDataset<std::uint8_t>(g, where, "dones", H5T_NATIVE_UINT8, 1, nullptr);
    if (H5Lexists(g, "perturbed", H5P_DEFAULT) > 0) {
      e.perturbed = ReadDataset<std::uint8_t>(g, where, "perturbed", H5T_NATIVE_UINT8, 1, nullptr);
    }
  } catch (...) {
    H5Gclose(g);
    throw;
  }
  H5Gclose(g);
  FS_CHECK(e.actions.size() == 7u * e.num_samples, where, ": actions are not ", e.num_samples,
           " x 7");
  return e;
}

}  // namespace foresight::sim
