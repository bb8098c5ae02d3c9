#pragma once
// The game as a sequence of shows plus the rarely-changing tables around it (params,
// play-mode and score changes, messages). ONE writer thread appends (log reader or live
// client) while any number of readers read: shows live in fixed-size chunks that are
// never reallocated and are published through an atomic size; the side tables sit
// behind a small mutex. Shows are stored compactly (about 1 KB each, see
// compact_show.h) and expanded to model::WorldState on read.
//
// Endless live sessions: set_memory_bound() keeps only the most recent shows in memory
// and moves older ones to a spill file, read back on demand (show_history.h); the keys
// stay in memory, so every lookup covers the whole history. Without a bound (the default,
// and what log loading uses) every show stays in memory.
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/field_geometry.h"
#include "model/play_mode.h"
#include "model/player_type.h"
#include "model/server_params.h"
#include "model/team.h"
#include "model/world_state.h"

namespace monitor {

struct ShowKey {
  int cycle = 0;
  int sub_step = 0;  // stoppages repeat a cycle: 0, 1, 2, ...
  bool operator==(const ShowKey&) const = default;
};

struct PlayModeChange {
  std::size_t show_index = 0;  // the first show in the new mode (size() if none yet)
  int cycle = 0;
  model::PlayMode mode = model::PlayMode::Null;
  bool operator==(const PlayModeChange&) const = default;
};

struct ScoreChange {  // names, scores or penalties changed (goals, team connect, ...)
  std::size_t show_index = 0;
  int cycle = 0;
  model::Team left, right;
  bool operator==(const ScoreChange&) const = default;
};

struct ServerMessage {  // (msg T B "...")
  int cycle = 0;
  int board = 1;
  std::string text;            // raw bytes, not necessarily UTF-8
  std::size_t show_index = 0;  // shows appended before it arrived (keeps log order)
  bool operator==(const ServerMessage&) const = default;
};

// (change_player_type l 3 5) or (change_player_type l 1 goalie)
struct PlayerTypeChange {
  std::size_t show_index = 0;
  int cycle = 0;
  model::Side side = model::Side::Left;
  int unum = 0;
  int type_id = -1;  // -1 for a goalie change
  bool goalie = false;
  bool operator==(const PlayerTypeChange&) const = default;
};

// String-valued parameters (log dirs, ...), kept so a log can be written back.
using StringParams = std::map<std::string, std::string, std::less<>>;

struct GameParams {  // from server_param / player_param / player_type
  model::ParamSet server, player;
  StringParams server_strings, player_strings;
  model::PlayerTypes player_types;                // indexed by id
  std::vector<model::ParamSet> player_type_params;  // every field as sent, indexed by id
  model::FieldGeometry geometry;                    // field_geometry_from(server)
  bool has_server = false, has_player = false;
  bool operator==(const GameParams&) const = default;
};

// How much of a long session stays in memory (Timeline::set_memory_bound).
struct MemoryBound {
  // The most recent shows kept in memory; older ones go, 256 at a time, to a spill file and
  // are read back when asked for. 0: every show stays in memory.
  std::size_t shows = 0;
  // The most recent messages kept; older ones are dropped and counted
  // (StorageStats::messages_dropped). 0: all are kept.
  std::size_t messages = 0;
  std::string spill_dir;  // "": $TMPDIR, else /tmp. The file is unlinked as soon as it is made.
};

// For the live paths (GUI, record): an hour of shows at 10 a second (36,000, ~34 MB packed,
// about four full matches, so a whole match scrubs from memory) and 50,000 messages (~5 MB,
// more than a match sends with send_comms on). A 24-hour session (864,000 shows) then
// holds ~43 MB of shows, keys and dictionaries plus those messages, instead of ~0.9 GB.
inline MemoryBound live_memory_bound() { return {36000, 50000, {}}; }

struct StorageStats {
  std::size_t shows_in_memory = 0;
  std::size_t shows_spilled = 0;   // older than the bound, in the spill file
  std::uint64_t spill_file_bytes = 0;
  std::uint64_t chunk_reads = 0;   // spilled chunks read back (cache misses)
  std::size_t messages_dropped = 0;
  // Empty while all is well; else the first spill error, said once. After a write error
  // (unwritable dir, disk full) nothing more is spilled and the newer shows stay in memory.
  std::string status;
};

namespace detail {
class ShowHistory;  // chunked, spillable storage of the shows, show_history.h
struct ShowStore;   // compact storage dictionaries, show_store.h
struct PackedShow;
struct ForeignIndex;
}

class Timeline {
 public:
  Timeline();
  ~Timeline();
  Timeline(const Timeline&) = delete;
  Timeline& operator=(const Timeline&) = delete;

  // ---- writer (one thread at a time) ----
  void set_params(GameParams params);
  void set_server_params(model::ParamSet numbers, StringParams strings);
  void set_player_params(model::ParamSet numbers, StringParams strings);
  // Stores `type` at index type.id (growing the table); `all` holds every field sent.
  void set_player_type(const model::PlayerType& type, model::ParamSet all = {});
  // Appends a show. Its play mode / teams also update the current ones (monitor shows).
  void append_show(const model::WorldState& world);
  // A show packed by another store (a log block parsed on a helper thread), appended as
  // append_show would append it: it takes the current play mode / teams unless it carried
  // its own. False when it does not fit; then nothing was appended and the caller applies
  // the show's text instead.
  bool append_packed(const detail::PackedShow& show, const detail::ShowStore& from,
                     detail::ForeignIndex& map, bool own_play_mode, bool own_teams);
  // A log's show line decoded straight into the compact store (packed_show_decoder.h),
  // appended as append_show would append its decoded world. False when the line is not in
  // the exact log layout: then nothing was appended and the caller decodes it generally.
  bool append_show_line(std::string_view line);
  void add_message(ServerMessage message);  // show_index is filled in here
  void set_player_type_of(PlayerTypeChange change);  // show_index is filled in here
  // Log-only lines: (playmode T name) and (team T L R sl sr ...). They apply to the
  // shows that follow (log shows carry no pm/tm).
  void note_play_mode(int cycle, model::PlayMode mode);
  void note_teams(int cycle, const model::Team& left, const model::Team& right);
  // The play mode and teams the next log show inherits (the last noted or shown).
  model::PlayMode current_play_mode() const;
  std::array<model::Team, 2> current_teams() const;
  // From now on keep at most `bound` in memory (see MemoryBound; call it on the writer
  // thread or before the writer starts). Shows already past the bound are spilled at once.
  void set_memory_bound(MemoryBound bound);

  // ---- readers: never tear, never block the writer for long ----
  std::size_t size() const;
  bool empty() const { return size() == 0; }
  // Expanded from compact storage (read back from the spill file when it was spilled: a
  // fraction of a ms, then cached); throws std::out_of_range past size(). A spilled show
  // whose bytes cannot be read back comes as an empty world of its cycle (see status).
  model::WorldState world(std::size_t index) const;
  ShowKey key(std::size_t index) const;
  std::optional<std::size_t> index_of(int cycle, int sub_step = 0) const;  // exact match
  std::size_t index_at_or_after(int cycle) const;  // for scrubbing; size() if none
  std::vector<PlayModeChange> play_mode_changes() const;
  std::vector<ScoreChange> score_changes() const;
  std::vector<PlayerTypeChange> player_type_changes() const;
  GameParams params() const;
  // Two parts of params() without copying the rest (the maps of every parameter): per frame.
  model::FieldGeometry geometry() const;
  model::PlayerTypes player_types() const;
  // Messages are numbered from 0 in arrival order. Under a message bound the oldest are
  // dropped: messages() holds the kept ones, the last messages().size() numbers.
  std::vector<ServerMessage> messages() const;
  std::size_t message_count() const;  // every message ever added, dropped ones included
  std::vector<ServerMessage> messages_from(std::size_t first) const;  // [first, count), kept ones
  std::size_t memory_bytes() const;  // for the 12 MB budget (game1)
  // Shows that did not fit the compact encoding and are kept whole (should be ~0).
  std::size_t uncompact_show_count() const;
  StorageStats storage_stats() const;

 private:
  std::unique_ptr<detail::ShowHistory> history_;
  mutable std::mutex side_mutex_;  // guards everything below
  GameParams params_;
  std::vector<PlayModeChange> play_mode_changes_;
  std::vector<ScoreChange> score_changes_;
  std::vector<PlayerTypeChange> player_type_changes_;
  std::deque<ServerMessage> messages_;
  std::size_t messages_dropped_ = 0;
  std::size_t message_bound_ = 0;
  std::size_t message_bytes_ = 0;
  model::PlayMode current_mode_ = model::PlayMode::BeforeKickOff;
  std::array<model::Team, 2> current_teams_;
};

}  // namespace monitor
