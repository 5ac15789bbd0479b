// The structure-aware mutator of the PSLG targets (fuzz/pslg_mutator.h), linked into each of
// them by circumspect_fuzz_target(... PSLG_MUTATOR): half of the mutations are libFuzzer's own
// byte mutations, the rest make a constraint degeneracy on the decoded PSLG.
#include <cstddef>
#include <cstdint>

#include "fuzz/decode.h"
#include "fuzz/pslg_mutator.h"

extern "C" size_t LLVMFuzzerMutate(uint8_t* data, size_t size, size_t max_size);

// The targets decode at most these; a mutation never makes more.
static constexpr std::size_t kMaxPoints = circumspect::fuzz::kCdtTargetMaxPoints;
static constexpr std::size_t kMaxSegments = circumspect::fuzz::kCdtTargetMaxSegments;

extern "C" size_t LLVMFuzzerCustomMutator(uint8_t* data, size_t size, size_t max_size,
                                          unsigned int seed) {
  return circumspect::fuzz::mutate_pslg_bytes(data, size, max_size, seed, kMaxPoints, kMaxSegments,
                                              &LLVMFuzzerMutate);
}
