#ifndef FORESIGHT_CORE_HDF5_LOCK_H_
#define FORESIGHT_CORE_HDF5_LOCK_H_
// One process-wide lock held around every HDF5 call in foresight (demo writer and reader, the
// training loader). Debian's libhdf5 is built thread-safe, but a build without
// --enable-threadsafe corrupts its global state when two threads enter it, and the library a
// binary finds at run time is not always the one it was built against: `foresight demos
// --jobs 14` on the GPU machine segfaulted whenever several tasks merged their files at once.
// HDF5 serialises its calls internally anyway, so the lock costs no parallelism.

#include <mutex>

namespace foresight {

std::mutex& Hdf5Mutex();

}  // namespace foresight

#endif  // FORESIGHT_CORE_HDF5_LOCK_H_
