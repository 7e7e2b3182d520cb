// The JSON API of `foldkit serve` over real HTTP on 127.0.0.1 (an in-process server on a free
// port, cpp-httplib's client): uploads, net and kit jobs, files, events, cancel, and the
// 400/403/404/413/429 answers. Models are the tiny ones of examples/geometry so each job takes
// well under a second.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "serve/serve_app.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const fs::path kSource = FOLDKIT_SOURCE_DIR;
const std::string kCube = slurp(kSource / "examples/geometry/cube.off");
const std::string kIcosahedron = slurp(kSource / "examples/geometry/icosahedron.off");

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("foldkit-serve-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// A server on a free port, serving from its own thread until the fixture ends.
struct RunningServer {
  explicit RunningServer(foldkit::serve::ServeOptions o, bool keep_data = false)
      : data(o.store.data_dir), keep(keep_data), app(std::move(o)) {
    port = app.bind();
    thread = std::thread([this] { app.run(); });
  }
  ~RunningServer() {
    app.stop();
    thread.join();
    std::error_code ec;
    if (!keep) fs::remove_all(data, ec);
  }
  std::string data;
  bool keep = false;
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(30, 0);
    return c;
  }
  foldkit::serve::ServeApp app;
  int port = 0;
  std::thread thread;
};

foldkit::serve::ServeOptions options_for(const fs::path& data) {
  foldkit::serve::ServeOptions o;
  o.host = "127.0.0.1";
  o.port = 0;
  o.web_dir = (kSource / "web").string();
  o.http_threads = 8;
  o.store.data_dir = data.string();
  o.store.templates_dir = (kSource / "templates").string();
  o.store.workers = 2;
  o.store.job_time_limit_seconds = 30;
  return o;
}

std::string upload(httplib::Client& c, const std::string& name, const std::string& body) {
  auto r = c.Post(("/api/models?name=" + name).c_str(), body, "application/octet-stream");
  EXPECT_TRUE(r);
  if (!r) return "";
  EXPECT_EQ(r->status, 201) << r->body;
  return json::parse(r->body).value("id", "");
}

std::string submit(httplib::Client& c, const json& job, int expected = 202) {
  auto r = c.Post("/api/jobs", job.dump(), "application/json");
  EXPECT_TRUE(r);
  if (!r) return "";
  EXPECT_EQ(r->status, expected) << r->body;
  return r->status == 202 ? json::parse(r->body).value("id", "") : "";
}

json wait_finished(httplib::Client& c, const std::string& id, double seconds = 60) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  json s;
  while (std::chrono::steady_clock::now() < until) {
    auto r = c.Get(("/api/jobs/" + id).c_str());
    if (!r || r->status != 200) return json{{"state", "http error"}};
    s = json::parse(r->body);
    const std::string state = s["state"];
    if (state == "done" || state == "failed" || state == "cancelled") return s;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return s;
}

json small_net_job(const std::string& model) {
  return {{"model", model}, {"faces", 20}, {"height_mm", 60}, {"max_nets", 2000}, {"time_limit", 20}};
}

bool lists(const json& files, const std::string& name) {
  return std::find(files.begin(), files.end(), name) != files.end();
}

}  // namespace

TEST(ServeApi, UploadAnswersWithTheInfoFields) {
  RunningServer s(options_for(fresh_dir("upload")));
  auto c = s.client();
  auto r = c.Post("/api/models?name=cube.off", kCube, "application/octet-stream");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json j = json::parse(r->body);
  EXPECT_EQ(j["info"]["faces"], 12);
  EXPECT_EQ(j["info"]["closed"], true);
  EXPECT_EQ(j["info"]["repair_auto"], "keep");
  EXPECT_EQ(j["info"]["file"], "cube.off");
  auto mesh = c.Get(("/api/models/" + j["id"].get<std::string>() + "/mesh").c_str());
  ASSERT_TRUE(mesh);
  EXPECT_EQ(json::parse(mesh->body)["indices"].size(), 36u);
}

TEST(ServeApi, ZipOfAGltfWithItsFilesUploads) {
  RunningServer s(options_for(fresh_dir("zip")));
  auto c = s.client();
  // tests/serve/data/cube-gltf.zip: cube/cube.gltf and its cube/cube.bin, deflated.
  const std::string zip = slurp(kSource / "tests/serve/data/cube-gltf.zip");
  auto r = c.Post("/api/models?name=cube-gltf.zip", zip, "application/zip");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json j = json::parse(r->body);
  EXPECT_EQ(j["info"]["faces"], 12);
  EXPECT_EQ(j["info"]["unit"], "m");
  EXPECT_NEAR(j["info"]["bbox_size_mm"][0].get<double>(), 50.0, 1e-3);
  EXPECT_EQ(j["name"], "cube");
  const json done = wait_finished(c, submit(c, small_net_job(j["id"])));
  EXPECT_EQ(done["state"], "done") << done.dump();
  // An entry naming a file outside the folder is refused, and nothing is kept.
  r = c.Post("/api/models?name=escape.zip", slurp(kSource / "tests/serve/data/escape.zip"), "application/zip");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_NE(json::parse(r->body)["error"].get<std::string>().find("outside"), std::string::npos) << r->body;
  EXPECT_FALSE(fs::exists(fs::path(s.data) / "models" / "escape.off"));
  r = c.Post("/api/models?name=junk.zip", std::string("not a zip at all"), "application/zip");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
}

TEST(ServeApi, MalformedModelIs400WithTheCliMessage) {
  RunningServer s(options_for(fresh_dir("bad")));
  auto c = s.client();
  auto r = c.Post("/api/models?name=broken.off", std::string("OFF\n3 1 0\n0 0 0\n"), "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  const std::string message = json::parse(r->body)["error"];
  EXPECT_NE(message.find("broken.off"), std::string::npos) << message;
  EXPECT_EQ(message.find("models/"), std::string::npos) << message;  // no server path in it
}

TEST(ServeApi, UnknownExtensionAndMissingNameAre400) {
  RunningServer s(options_for(fresh_dir("ext")));
  auto c = s.client();
  auto r = c.Post("/api/models?name=notes.txt", kCube, "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  r = c.Post("/api/models", kCube, "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
}

TEST(ServeApi, UploadOverTheLimitIs413) {
  auto o = options_for(fresh_dir("limit"));
  o.max_upload_bytes = 256;
  RunningServer s(o);
  auto c = s.client();
  auto r = c.Post("/api/models?name=cube.off", kCube, "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 413);
  EXPECT_NE(r->body.find("limit"), std::string::npos) << r->body;
}

TEST(ServeApi, CrossOriginWritesAreRefused) {
  RunningServer s(options_for(fresh_dir("origin")));
  auto c = s.client();
  httplib::Headers h = {{"Origin", "http://elsewhere.example"}};
  auto r = c.Post("/api/models?name=cube.off", h, kCube, "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 403);
  // The page's own origin is fine.
  h = {{"Origin", "http://127.0.0.1:" + std::to_string(s.port)}};
  r = c.Post("/api/models?name=cube.off", h, kCube, "application/octet-stream");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 201);
}

TEST(ServeApi, NetJobGivesSheetsNetAndAnimation) {
  RunningServer s(options_for(fresh_dir("net")));
  auto c = s.client();
  const std::string model = upload(c, "icosahedron.off", kIcosahedron);
  const std::string id = submit(c, small_net_job(model));
  ASSERT_FALSE(id.empty());
  const json done = wait_finished(c, id);
  ASSERT_EQ(done["state"], "done") << done.dump();
  EXPECT_EQ(done["progress"], 1.0);
  EXPECT_EQ(done["verdict"]["linear"]["status"], "free") << done["verdict"].dump();
  const json& files = done["files"];
  for (const char* name :
       {"icosahedron.pdf", "icosahedron.svg", "icosahedron.net.json", "icosahedron.gltf", "icosahedron.fold",
        "icosahedron-storyboard.svg", "icosahedron-p1.gpgl", "icosahedron-p1.hpgl", "kit.pdf"})
    EXPECT_TRUE(lists(files, name)) << name << " not in " << files.dump();
  auto svg = c.Get(("/api/jobs/" + id + "/files/icosahedron.svg").c_str());
  ASSERT_TRUE(svg);
  EXPECT_EQ(svg->status, 200);
  EXPECT_EQ(svg->get_header_value("Content-Type"), "image/svg+xml");
  EXPECT_NE(svg->body.find("<svg"), std::string::npos);
  auto pdf = c.Get(("/api/jobs/" + id + "/files/icosahedron.pdf").c_str());
  ASSERT_TRUE(pdf);
  EXPECT_EQ(pdf->body.rfind("%PDF", 0), 0u);
}

TEST(ServeApi, UniformPathJobSearchesForAUniformlyFoldableNet) {
  RunningServer s(options_for(fresh_dir("uniform")));
  auto c = s.client();
  const std::string model = upload(c, "icosahedron.off", kIcosahedron);
  json j = small_net_job(model);
  j["path"] = "uniform";
  const std::string id = submit(c, j);
  ASSERT_FALSE(id.empty());
  const json done = wait_finished(c, id);
  ASSERT_EQ(done["state"], "done") << done.dump();
  EXPECT_EQ(done["verdict"]["uniform"]["status"], "free") << done["verdict"].dump();
  EXPECT_TRUE(done["verdict"]["linear"].contains("status")) << done["verdict"].dump();  // still certified
  auto net = c.Get(("/api/jobs/" + id + "/files/icosahedron.net.json").c_str());
  ASSERT_TRUE(net);
  EXPECT_NE(net->body.find("unfold_mesh, uniform path"), std::string::npos);  // the generator
}

TEST(ServeApi, CutJobSendsAPageToTheMockPlotter) {
  RunningServer s(options_for(fresh_dir("cut")));
  auto c = s.client();
  auto plotters = c.Get("/api/plotters");
  ASSERT_TRUE(plotters);
  EXPECT_EQ(json::parse(plotters->body)["devices"][0]["id"], "mock");
  const std::string net = submit(c, small_net_job(upload(c, "cube.off", kCube)));
  ASSERT_EQ(wait_finished(c, net)["state"], "done");
  json cut = {{"kind", "cut"}, {"job", net}, {"page", 1}, {"plotter", "mock"}};
  const std::string id = submit(c, cut);
  const json done = wait_finished(c, id);
  ASSERT_EQ(done["state"], "done") << done.dump();
  EXPECT_NE(done["message"].get<std::string>().find("bytes"), std::string::npos) << done["message"];
  cut["page"] = 99;
  const json bad = wait_finished(c, submit(c, cut));
  EXPECT_EQ(bad["state"], "failed");
  EXPECT_NE(bad["error"].get<std::string>().find("page"), std::string::npos) << bad.dump();
  cut["page"] = 1;
  cut["plotter"] = "laser";
  submit(c, cut, 400);
}

TEST(ServeApi, FilesOutsideTheJobListAre404) {
  RunningServer s(options_for(fresh_dir("traversal")));
  auto c = s.client();
  const std::string id = submit(c, small_net_job(upload(c, "cube.off", kCube)));
  ASSERT_EQ(wait_finished(c, id)["state"], "done");
  for (const std::string bad : {"job.json", "..%2Fjob.json", "..%2F..%2Fmodels", "%2Fetc%2Fpasswd", "nothing.svg"}) {
    auto r = c.Get(("/api/jobs/" + id + "/files/" + bad).c_str());
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 404) << bad;
  }
  auto r = c.Get("/api/jobs/0123456789abcdef");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
  r = c.Get("/api/jobs/../../etc");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 404);
}

TEST(ServeApi, BadJobOptionsAre400AndUnknownModel404) {
  RunningServer s(options_for(fresh_dir("badjob")));
  auto c = s.client();
  const std::string model = upload(c, "cube.off", kCube);
  json j = small_net_job(model);
  j["paper"] = "napkin";
  submit(c, j, 400);
  j = small_net_job(model);
  j["faces"] = -3;
  submit(c, j, 400);
  j = small_net_job(model);
  j["time_limit"] = 10000;  // above the server's limit
  submit(c, j, 400);
  j = small_net_job(model);
  j["path"] = "spiral";
  submit(c, j, 400);
  submit(c, small_net_job("0123456789abcdef"), 404);
  auto r = c.Post("/api/jobs", "{not json", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
}

TEST(ServeApi, EventsStreamTheJobUntilItEnds) {
  RunningServer s(options_for(fresh_dir("events")));
  auto c = s.client();
  const std::string id = submit(c, small_net_job(upload(c, "icosahedron.off", kIcosahedron)));
  std::string stream;
  auto r = c.Get(("/api/jobs/" + id + "/events").c_str(), [&](const char* data, std::size_t n) {
    stream.append(data, n);
    return true;
  });
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "text/event-stream");
  const std::size_t last = stream.rfind("data: ");
  ASSERT_NE(last, std::string::npos) << stream;
  const json final_state = json::parse(stream.substr(last + 6, stream.find("\n\n", last) - last - 6));
  EXPECT_EQ(final_state["state"], "done");
}

TEST(ServeApi, QueuedJobCancelsAndAFullQueueIs429) {
  auto o = options_for(fresh_dir("queue"));
  o.store.workers = 1;
  o.store.max_queued = 1;
  RunningServer s(o);
  auto c = s.client();
  const std::string model = upload(c, "icosahedron.off", kIcosahedron);
  std::vector<std::string> accepted;
  bool refused = false;
  for (int i = 0; i < 6 && !refused; ++i) {
    auto r = c.Post("/api/jobs", small_net_job(model).dump(), "application/json");
    ASSERT_TRUE(r);
    if (r->status == 429) {
      refused = true;
      EXPECT_NE(json::parse(r->body)["error"].get<std::string>().find("waiting"), std::string::npos);
    } else {
      ASSERT_EQ(r->status, 202);
      accepted.push_back(json::parse(r->body)["id"]);
    }
  }
  EXPECT_TRUE(refused);
  for (const auto& id : accepted) {
    auto r = c.Delete(("/api/jobs/" + id).c_str());
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
  }
  for (const auto& id : accepted) {
    const std::string state = wait_finished(c, id)["state"];
    EXPECT_TRUE(state == "cancelled" || state == "done") << state;  // the first may finish first
  }
  EXPECT_EQ(wait_finished(c, accepted.back())["state"], "cancelled");
}

TEST(ServeApi, ManyConcurrentJobsAllComplete) {
  auto o = options_for(fresh_dir("load"));
  o.store.max_queued = 64;
  RunningServer s(o);
  std::string model;
  {
    auto c = s.client();
    model = upload(c, "cube.off", kCube);
  }
  const int clients = 4, per_client = 3;
  std::vector<std::string> states(clients * per_client);
  std::vector<std::thread> threads;
  for (int k = 0; k < clients; ++k)
    threads.emplace_back([&, k] {
      auto c = s.client();
      std::vector<std::string> ids;
      for (int i = 0; i < per_client; ++i) ids.push_back(submit(c, small_net_job(model)));
      for (int i = 0; i < per_client; ++i) states[k * per_client + i] = wait_finished(c, ids[i])["state"];
    });
  for (auto& t : threads) t.join();
  for (const auto& st : states) EXPECT_EQ(st, "done");
}

TEST(ServeApi, KitJobMakesKitPdf) {
  RunningServer s(options_for(fresh_dir("kit")));
  auto c = s.client();
  const std::string cube = upload(c, "cube.off", kCube);
  const std::string ico = upload(c, "icosahedron.off", kIcosahedron);
  const json kit = {{"kind", "kit"},
                    {"title", "Solids"},
                    {"audience", "ages 10-12"},
                    {"copies", 2},
                    {"max_nets", 2000},
                    {"time_limit", 20},
                    {"models", {{{"model", cube}, {"height_mm", 50}}, {{"model", ico}, {"height_mm", 50}}}}};
  const std::string id = submit(c, kit);
  const json done = wait_finished(c, id);
  ASSERT_EQ(done["state"], "done") << done.dump();
  EXPECT_TRUE(lists(done["files"], "kit.pdf"));
  EXPECT_TRUE(lists(done["files"], "report.json"));
  ASSERT_TRUE(lists(done["files"], "kit.zip"));
  auto zip = c.Get(("/api/jobs/" + id + "/files/kit.zip").c_str());
  ASSERT_TRUE(zip);
  EXPECT_EQ(zip->get_header_value("Content-Type"), "application/zip");
  EXPECT_EQ(zip->body.rfind("PK\x03\x04", 0), 0u);
  ASSERT_GT(zip->body.size(), 22u);
  const std::string end = zip->body.substr(zip->body.size() - 22);
  EXPECT_EQ(end.rfind("PK\x05\x06", 0), 0u);  // the end record, with every file of the kit in it
  const int entries = static_cast<unsigned char>(end[10]) | static_cast<unsigned char>(end[11]) << 8;
  EXPECT_EQ(entries, static_cast<int>(done["files"].size()) - 1);
  EXPECT_TRUE(lists(done["files"], "cube.pdf"));
  EXPECT_TRUE(lists(done["files"], "icosahedron.pdf"));
  EXPECT_EQ(done["models"].size(), 2u);
}

TEST(ServeApi, DataFolderKeepsJobsAcrossARestart) {
  const fs::path data = fresh_dir("restart");
  std::string id;
  {
    RunningServer s(options_for(data), /*keep_data=*/true);
    auto c = s.client();
    id = submit(c, small_net_job(upload(c, "cube.off", kCube)));
    ASSERT_EQ(wait_finished(c, id)["state"], "done");
  }
  RunningServer s(options_for(data));
  auto c = s.client();
  auto r = c.Get(("/api/jobs/" + id).c_str());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  EXPECT_EQ(json::parse(r->body)["state"], "done");
  auto svg = c.Get(("/api/jobs/" + id + "/files/cube.svg").c_str());
  ASSERT_TRUE(svg);
  EXPECT_EQ(svg->status, 200);
}

TEST(ServeApi, ServesThePage) {
  RunningServer s(options_for(fresh_dir("page")));
  auto c = s.client();
  auto r = c.Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(r->body.find("foldkit"), std::string::npos);
  r = c.Get("/api/options");
  ASSERT_TRUE(r);
  EXPECT_TRUE(lists(json::parse(r->body)["papers"], "a4"));
}
