#include "core/hdf5_lock.h"

namespace foresight {

std::mutex& Hdf5Mutex() {
  static std::mutex* mu = new std::mutex();  // never destroyed: files may close after exit
  return *mu;
}

}  // namespace foresight
