#pragma once
// The marks of code that every backend shares: compiled for the host and, under nvcc, for the
// device too (src/dem/kernels/; tests/device/ proves they compile there).
#if defined(__CUDACC__)
#define SPREADSIM_HOST_DEVICE __host__ __device__
#else
#define SPREADSIM_HOST_DEVICE
#endif

// A kernel function: host and device, and forced inline. One call left in PairBatch::evaluate
// stops its loop from vectorising, and the compiler's own budget gives up on the contact roles as
// the translation unit grows (it did: the pile ran at half speed).
#if defined(__CUDACC__)
#define SPREADSIM_KERNEL __host__ __device__ __forceinline__
#elif defined(__GNUC__)
#define SPREADSIM_KERNEL [[gnu::always_inline]] inline
#else
#define SPREADSIM_KERNEL inline
#endif
