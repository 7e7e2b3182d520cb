#include "foldkit/plotter/send_job.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/encode_hpgl.hpp"
#include "foldkit/plotter/file_transport.hpp"
#include "foldkit/plotter/mock_transport.hpp"
#include "test_helpers.hpp"

namespace foldkit::plotter {
namespace {

using ::testing::HasSubstr;

// Records what the sender writes, chunk by chunk, on top of a mock device.
class RecordingTransport : public Transport {
 public:
  explicit RecordingTransport(MockTransportOptions o = {}) : mock(std::move(o)) {}
  void write(std::string_view bytes) override {
    writes.emplace_back(bytes);
    mock.write(bytes);
  }
  std::string read(std::chrono::milliseconds t) override { return mock.read(t); }
  TransportStatus status() const override { return mock.status(); }
  MockTransport mock;
  std::vector<std::string> writes;
};

SendOptions fast() {
  SendOptions o;
  o.poll_interval = std::chrono::milliseconds(0);
  o.ready_timeout = std::chrono::milliseconds(2000);
  return o;
}

EncodedJob grid_job() {
  const auto layout = read_layout_file(test::data("layout/hexagon-grid.layout.json"));
  const PlannedJob plan = plan_paths(cut_job_from_layout(layout, 0, test::material("card-160gsm")));
  return encode_gpgl(plan, *find_silhouette_model("cameo3"));
}

TEST(SendJob, MockPlotterReceivesTheWholeJobInEtxChunks) {
  const EncodedJob job = grid_job();
  ASSERT_GT(job.bytes.size(), 3000u);  // several chunks
  RecordingTransport t;
  const SendResult r = send_job(t, job, fast());
  EXPECT_EQ(t.mock.device().job_bytes(), job.bytes);
  EXPECT_EQ(r.bytes_sent, job.bytes.size());
  EXPECT_EQ(r.device_model, "CAMEO 3 V1.60");
  EXPECT_EQ(t.mock.device().inits(), 1);
  int job_chunks = 0;
  for (const std::string& w : t.writes) {
    if (w == "\x1b\x05" || w == "\x1b\x04" || w == "FG\x03") continue;
    ++job_chunks;
    EXPECT_LE(w.size(), 1024u);
    EXPECT_EQ(w.back(), '\x03');
  }
  EXPECT_EQ(job_chunks, r.chunks);
  EXPECT_GE(job_chunks, 3);
  // One status poll before the job, one before every later chunk.
  EXPECT_EQ(t.mock.device().status_polls(), r.chunks);
  // The decoded bytes give back the strokes of the plan.
  EXPECT_EQ(t.mock.device().decoded().strokes.size(), job.spans.size());
  EXPECT_TRUE(t.mock.device().decoded().ended);
}

TEST(SendJob, WaitsWhileThePlotterIsMoving) {
  MockTransportOptions o;
  o.device.busy_polls = 5;
  MockTransport t(o);
  const EncodedJob job = grid_job();
  const SendResult r = send_job(t, job, fast());
  EXPECT_EQ(t.device().job_bytes(), job.bytes);
  EXPECT_EQ(r.status_polls, r.chunks + 5);
}

TEST(SendJob, VanishingDeviceNamesThePathItInterrupted) {
  const EncodedJob job = grid_job();
  MockTransportOptions o;
  o.vanish_after_bytes = 2500;  // escapes + FG + a bit more than two chunks
  MockTransport t(o);
  try {
    send_job(t, job, fast());
    FAIL() << "no error";
  } catch (const SendError& e) {
    ASSERT_TRUE(e.path().has_value());
    EXPECT_THAT(e.what(), HasSubstr("page 1, path " + std::to_string(e.path()->source_path)));
    EXPECT_THAT(e.what(), HasSubstr("disconnected"));
    EXPECT_LT(e.bytes_sent(), job.bytes.size());
    // The failing chunk started inside or before the reported path.
    EXPECT_GT(e.path()->end, e.bytes_sent());
  }
  EXPECT_FALSE(t.status().connected);
}

TEST(SendJob, NoMediaIsAnError) {
  MockTransportOptions o;
  o.device.idle_status = '2';
  MockTransport t(o);
  try {
    send_job(t, grid_job(), fast());
    FAIL();
  } catch (const SendError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no media loaded"));
    EXPECT_THAT(e.what(), HasSubstr("before the first path"));
  }
  EXPECT_TRUE(t.device().job_bytes().empty());
}

TEST(SendJob, RegistrationMarksMustBeFound) {
  const PlannedJob plan = plan_paths(cut_job_from_layout(test::two_pieces(), 1, test::material("card-160gsm")));
  const EncodedJob job = encode_gpgl(plan, *find_silhouette_model("cameo3"));
  {
    MockTransport t;
    EXPECT_NO_THROW(send_job(t, job, fast()));
    EXPECT_TRUE(decode_gpgl(t.device().job_bytes()).registration_search);
  }
  MockTransportOptions o;
  o.device.marks_found = false;
  MockTransport t(o);
  try {
    send_job(t, job, fast());
    FAIL();
  } catch (const SendError& e) {
    EXPECT_THAT(e.what(), HasSubstr("registration marks not found"));
  }
  // Nothing after the search reached the plotter.
  EXPECT_EQ(t.device().job_bytes().find("M"), std::string::npos);
}

TEST(SendJob, PlainFileIsWrittenAtomicallyAtTheEnd) {
  const auto dir = std::filesystem::temp_directory_path() / "foldkit-plotter-send-test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "job.gpgl").string();
  std::filesystem::remove(path);
  const EncodedJob job = grid_job();
  {
    FileTransport t(path);
    EXPECT_FALSE(t.status().can_read);
    t.write("partial");
    EXPECT_FALSE(std::filesystem::exists(path));  // nothing until finish()
  }
  FileTransport t(path);
  send_job(t, job, fast());
  // A plain file gets the job only: no escapes.
  EXPECT_EQ(read_file(path), job.bytes);
  std::filesystem::remove_all(dir);
}

TEST(SendJob, HpglGoesInSemicolonChunks) {
  const PlannedJob plan = plan_paths(cut_job_from_layout(
      read_layout_file(test::data("layout/hexagon-grid.layout.json")), 0, test::material("card-160gsm")));
  const EncodedJob job = encode_hpgl(plan);
  RecordingTransport t;
  send_job(t, job, fast());
  std::string all;
  for (const std::string& w : t.writes) {
    EXPECT_LE(w.size(), 1024u);
    EXPECT_EQ(w.back(), ';');
    all += w;
  }
  EXPECT_EQ(all, job.bytes);
}

}  // namespace
}  // namespace foldkit::plotter
