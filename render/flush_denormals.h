#pragma once
// Flush-to-zero and denormals-are-zero for the current thread (Embree's requirement for render
// threads, and the mode every render computation runs in, so results do not depend on which
// thread computed them). The previous mode comes back when it goes out of scope, so TBB worker
// threads shared with other code are left as they were found.

#include <pmmintrin.h>
#include <xmmintrin.h>

namespace liondance::render {

class ScopedFlushDenormals {
 public:
  ScopedFlushDenormals() : saved_(_mm_getcsr()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
  ~ScopedFlushDenormals() { _mm_setcsr(saved_); }
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;

 private:
  unsigned saved_;
};

}  // namespace liondance::render
