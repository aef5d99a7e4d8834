// libFuzzer target: the study journal reader. Bad input may only throw std::invalid_argument.
#include <stdexcept>

#include "fuzz_support.h"
#include "study/journal.h"
#include "wear/servo_params.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const wearlab::wear::ServoTable table =
      wearlab::wear::load_servo_table(wearlab::fuzz::data_dir() / "robots/aibo_ers7/servos.toml");
  try {
    wearlab::study::parse_journal(wearlab::fuzz::as_text(data, size), "fuzz.jsonl", table);
  } catch (const std::invalid_argument&) {}
  return 0;
}
