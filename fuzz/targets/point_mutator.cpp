// The structure-aware mutator of the point targets (fuzz/mutator.h), linked into each of them
// by circumspect_fuzz_target(... MUTATOR): half of the mutations are libFuzzer's own byte
// mutations, the rest make a degeneracy on the decoded points.
#include <cstddef>
#include <cstdint>

#include "fuzz/mutator.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

// The targets decode at most this many points; a mutation never makes more.
static constexpr std::size_t kMaxPoints = 64;

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size,
                                          unsigned int seed) {
  return circumspect::fuzz::mutate_bytes(data, size, max_size, seed, kMaxPoints, &LLVMFuzzerMutate);
}
