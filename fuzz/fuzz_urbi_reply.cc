// libFuzzer target: the URBI reply and command parsers. Malformed lines give nothing; nothing
// may throw.
#include "aibo/urbi/urbi_protocol.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = wearlab::fuzz::as_text(data, size);
  std::string error;
  if (const auto reply = wearlab::aibo::parse_urbi_reply(text, &error)) {
    wearlab::aibo::parse_urbi_number(reply->text, &error);
    wearlab::aibo::parse_urbi_number_list(reply->text, &error);
  }
  wearlab::aibo::parse_urbi_number_list(text, &error);
  wearlab::aibo::parse_urbi_commands(text, &error);
  wearlab::aibo::quote_urbi_line(text);
  return 0;
}
