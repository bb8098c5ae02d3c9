// The whole-buffer gzip inflate (libdeflate) gives zlib's text for clean .gz data, gives up
// on anything else, and the reader then still loads the valid prefix through zlib.
#include <gtest/gtest.h>
#include <zlib.h>

#include <string>

#include "monitor/gzip_whole.h"
#include "monitor/rcg_reader.h"
#include "test_rcg_util.h"

namespace monitor {
namespace {

using test::fixture_path;

// `text` as one gzip member, deflated by zlib.
std::string gzip_member(std::string_view text) {
  z_stream zs{};
  EXPECT_EQ(deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&zs, static_cast<uLong>(text.size())) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  zs.avail_in = static_cast<uInt>(text.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

TEST(GzipWhole, AFixtureInflatesToZlibsText) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
  const auto text = inflate_gzip_whole(packed);
  ASSERT_TRUE(text);
  EXPECT_EQ(text->view(), test::gunzip_file(fixture_path("game4_short_v6.rcg.gz")));
}

TEST(GzipWhole, MembersInflateInOrderEvenWhenTheLastTrailerUndersizesTheWhole) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  // A big member first and a tiny one last: the last ISIZE (7 bytes) says nothing of the rest.
  const std::string_view head = std::string_view(plain).substr(0, plain.size() - 7);
  const std::string_view tail = std::string_view(plain).substr(plain.size() - 7);
  const auto text = inflate_gzip_whole(gzip_member(head) + gzip_member(tail));
  ASSERT_TRUE(text);
  EXPECT_EQ(text->view(), plain);
}

TEST(GzipWhole, GivesUpOnCutFlippedOrTrailingBytes) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
  for (std::size_t cut : {std::size_t{1}, std::size_t{10}, packed.size() / 2, packed.size() - 1})
    EXPECT_FALSE(inflate_gzip_whole(std::string_view(packed).substr(0, cut))) << "cut at " << cut;
  std::string flipped = packed;
  flipped[packed.size() / 2] ^= 0x10;
  EXPECT_FALSE(inflate_gzip_whole(flipped));
  EXPECT_FALSE(inflate_gzip_whole(packed + "junk"));
  std::string lying_size = packed;  // ISIZE of the trailer off by one
  lying_size[packed.size() - 4] ^= 0x01;
  EXPECT_FALSE(inflate_gzip_whole(lying_size));
  EXPECT_FALSE(inflate_gzip_whole("ULG5\n"));
}

TEST(GzipWhole, TwoMemberLogLoadsAsItsText) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string plain = test::gunzip_file(fixture_path("game4_short_v6.rcg.gz"));
  const std::size_t middle = plain.find("\n(show 100 ") + 1;
  const std::string packed = gzip_member(plain.substr(0, middle)) + gzip_member(plain.substr(middle));
  const LoadResult from_gzip = load_rcg_bytes(packed);
  const LoadResult from_text = load_rcg_bytes(plain);
  ASSERT_FALSE(from_gzip.error) << from_gzip.error->message;
  EXPECT_TRUE(from_gzip.gzip);
  EXPECT_EQ(from_gzip.text_bytes, plain.size());
  test::expect_equal_timelines(*from_text.timeline, *from_gzip.timeline);
}

// Whole-buffer inflate reports its share when done, then the parse goes on to the total.
TEST(GzipWhole, ProgressReportsTheInflateThenTheParse) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
  std::vector<std::uint64_t> done;
  const LoadResult r = load_rcg_bytes(packed, [&](std::uint64_t d, std::uint64_t total) {
    EXPECT_EQ(total, packed.size());
    done.push_back(d);
  });
  ASSERT_FALSE(r.error);
  ASSERT_GE(done.size(), 2u);
  EXPECT_GT(done.front(), 0u);
  EXPECT_LT(done.front(), packed.size());
  EXPECT_EQ(done.back(), packed.size());
  for (std::size_t i = 1; i < done.size(); ++i) EXPECT_GE(done[i], done[i - 1]);
}

// A cut .gz goes the zlib way: the shows before the cut, and a "truncated" fault.
TEST(GzipWhole, ACutGzipFileStillLoadsItsPrefixFromDisk) {
  FIELDLENS_REQUIRE_FIXTURE("game4_short_v6.rcg.gz");
  const std::string packed = test::read_file(fixture_path("game4_short_v6.rcg.gz"));
  const std::string path = ::testing::TempDir() + "/fieldlens_cut_log.rcg.gz";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fwrite(packed.data(), 1, packed.size() * 3 / 4, f);
    std::fclose(f);
  }
  const LoadResult cut = load_rcg_file(path);
  const LoadResult same_bytes = load_rcg_bytes(std::string_view(packed).substr(0, packed.size() * 3 / 4));
  std::remove(path.c_str());
  ASSERT_TRUE(cut.error);
  EXPECT_NE(cut.error->message.find("truncated"), std::string::npos) << cut.error->message;
  EXPECT_GT(cut.timeline->size(), 100u);
  ASSERT_TRUE(same_bytes.error);
  EXPECT_EQ(cut.error->message, same_bytes.error->message);
  test::expect_equal_timelines(*same_bytes.timeline, *cut.timeline);
}

}  // namespace
}  // namespace monitor
