#ifndef FORESIGHT_CORE_HDF5_LOCK_H_
#define FORESIGHT_CORE_HDF5_LOCK_H_
// One process-wide lock held around every HDF5 call in foresight (demo writer and reader, the
// training loader). Debian's libhdf5 is built thread-safe, but a build without
// --enable-threadsafe corrupts its global state when two threads enter it. Added while chasing
// a segfault of `foresight demos --jobs 14` on the GPU machine that came when several tasks
// merged their files at once; that crash is not explained yet, and this lock rules HDF5 out
// whatever library the binary finds. HDF5 serialises its calls internally anyway, so the lock
// costs no parallelism.
#include <mutex>

namespace foresight {

std::mutex& Hdf5Mutex();

}  // namespace foresight

#endif  // FORESIGHT_CORE_HDF5_LOCK_H_
