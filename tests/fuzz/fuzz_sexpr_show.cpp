// Fuzz target: the S-expression reader and every decoder behind apply_datagram.
// With clang it links libFuzzer (-fsanitize=fuzzer); with g++ it links
// fuzz_driver_main.cpp, which replays a seed corpus plus bounded random mutations.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "monitor/message_decoder.h"
#include "monitor/sexpr.h"
#include "monitor/show_decoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  {
    monitor::sexpr::Reader reader(text);
    for (int i = 0; i < 1 << 20; ++i) {
      const auto t = reader.next();
      if (t.kind == monitor::sexpr::TokenKind::End || t.kind == monitor::sexpr::TokenKind::Error) break;
      if (t.kind == monitor::sexpr::TokenKind::Atom) {
        (void)monitor::sexpr::parse_double(t.text);
        (void)monitor::sexpr::parse_state_word(t.text);
      }
    }
  }
  model::WorldState world;
  (void)monitor::decode_show(text, world, model::PlayMode::PlayOn, {});
  monitor::DecodedMsg msg;
  if (!monitor::decode_msg(text, msg)) (void)monitor::parse_change_player_type(msg.text, msg.cycle);
  // Through the timeline too: a show that decodes must read back equal.
  monitor::Timeline timeline;
  const auto outcome = monitor::apply_datagram(text, timeline);
  if (outcome.kind == monitor::DecodeOutcome::Show) {
    model::WorldState expected;
    monitor::decode_show(text, expected, model::PlayMode::BeforeKickOff, {});
    if (!(timeline.world(0) == expected)) __builtin_trap();
  }
  // The log loader's packed decoder: a line it takes reads back as decode_show reads it.
  monitor::Timeline packed;
  if (packed.append_show_line(text)) {
    model::WorldState expected;
    if (monitor::decode_show(text, expected, model::PlayMode::BeforeKickOff, {}) || !(packed.world(0) == expected))
      __builtin_trap();
  }
  return 0;
}
