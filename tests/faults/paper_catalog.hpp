#pragma once
// The size of faults/catalog: one file per paper study (Catalog.HasOneFilePerPaperStudyAndEveryFileParses
// names the ten). A test that loops over the catalog asserts this size first, so that an empty or
// partly missing catalog cannot pass it vacuously.
#include <cstddef>

namespace quadfault::faults::testing {

inline constexpr std::size_t kPaperStudies = 10;

}  // namespace quadfault::faults::testing
