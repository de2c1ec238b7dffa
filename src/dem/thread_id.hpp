// The calling thread's number inside an OpenMP parallel region (0 outside one, or in a
// build without OpenMP).
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace repose {

inline int thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

}  // namespace repose
