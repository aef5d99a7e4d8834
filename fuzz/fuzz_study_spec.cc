// libFuzzer target: the study spec reader (TOML). Bad input may only throw std::invalid_argument.
#include <stdexcept>

#include "fuzz_support.h"
#include "study/study_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    wearlab::study::parse_study_spec(std::string(wearlab::fuzz::as_text(data, size)), "fuzz.toml",
                                     wearlab::fuzz::data_dir());
  } catch (const std::invalid_argument&) {}
  return 0;
}
