// The real libusb transport against a fake Cameo 3 made with umockdev: the test bed emulates
// usbfs in this process (libumockdev-preload linked in), an ioctl handler plays the plotter
// (OUT URBs feed a FakeSilhouette, IN URBs wait for its replies), and the test decodes what the
// plotter received and compares it with the job. Exit 77 (ctest SKIP) without umockdev.
#include <sys/ioctl.h>  // before linux/usbdevice_fs.h, which needs _IOR and friends
#include <linux/usbdevice_fs.h>
#include <umockdev.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <chrono>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include "foldkit/plotter/cut_job.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/fake_silhouette.hpp"
#include "foldkit/plotter/resume_job.hpp"
#include "foldkit/plotter/send_job.hpp"
#include "foldkit/plotter/usb_transport.hpp"

using namespace foldkit::plotter;

namespace {

int failures = 0;
#define CHECK(cond)                                                                 \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                                   \
    }                                                                               \
  } while (0)

// Real Cameo 3 device + configuration descriptors (../shared/docs/plotters.md).
constexpr const char* kCameo3Descriptors =
    "12010002000000404D0B2F1100010000010109022000010100C0320904000002070102000705010240000007058202400000";

// The fake plotter behind usbfs. The ioctl handler runs on umockdev's thread; the mutex keeps
// the test's reads of the device state apart from it.
struct FakeUsbPlotter {
  std::mutex mutex;
  FakeSilhouette device;
  std::deque<UMockdevIoctlData*> completed;  // URBs ready to be reaped
  struct InUrb {
    UMockdevIoctlData* urb;
    UMockdevIoctlData* buffer;
  };
  std::deque<InUrb> waiting_in;             // IN URBs waiting for a reply
  std::string unread;                       // replies not yet handed to an IN URB
  std::optional<std::size_t> vanish_after;  // accept this many OUT bytes, then -ENODEV
  std::size_t out_bytes = 0;
  bool mute = false;  // swallow every reply (a plotter that hangs)
  int submits = 0, discards = 0;
  bool vanished = false;

  // Moves waiting IN URBs to `completed` as far as the device has replies.
  void serve_in_urbs() {
    if (mute) {
      device.take_replies();
      return;
    }
    unread += device.take_replies();
    while (!waiting_in.empty() && !unread.empty()) {
      const InUrb in = waiting_in.front();
      waiting_in.pop_front();
      auto* urb = reinterpret_cast<usbdevfs_urb*>(in.urb->data);
      const std::size_t n = std::min<std::size_t>(unread.size(), static_cast<std::size_t>(urb->buffer_length));
      // Into umockdev's copy of the buffer (synced back on completion) and, as the client
      // shares our address space, into the client's buffer itself.
      std::memcpy(in.buffer->data, unread.data(), n);
      std::memcpy(urb->buffer, unread.data(), n);
      unread.erase(0, n);
      urb->actual_length = static_cast<int>(n);
      urb->status = 0;
      umockdev_ioctl_data_unref(in.buffer);
      completed.push_back(in.urb);
    }
  }
};

gboolean handle_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer user_data) {
  auto& fake = *static_cast<FakeUsbPlotter*>(user_data);
  std::lock_guard<std::mutex> lock(fake.mutex);
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  switch (request) {
    case USBDEVFS_GET_CAPABILITIES: {
      UMockdevIoctlData* d = umockdev_ioctl_data_resolve(arg, 0, sizeof(guint32), nullptr);
      *reinterpret_cast<guint32*>(d->data) = USBDEVFS_CAP_BULK_CONTINUATION | USBDEVFS_CAP_NO_PACKET_SIZE_LIM |
                                             USBDEVFS_CAP_REAP_AFTER_DISCONNECT | USBDEVFS_CAP_ZERO_PACKET;
      umockdev_ioctl_data_unref(d);
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case USBDEVFS_GETDRIVER:  // no kernel driver bound
      umockdev_ioctl_client_complete(client, -1, ENODATA);
      return TRUE;
    case USBDEVFS_CLAIMINTERFACE:
    case USBDEVFS_RELEASEINTERFACE:
    case USBDEVFS_SETINTERFACE:
    case USBDEVFS_CLEAR_HALT: umockdev_ioctl_client_complete(client, 0, 0); return TRUE;
    case USBDEVFS_SUBMITURB: {
      if (fake.vanished) {
        umockdev_ioctl_client_complete(client, -1, ENODEV);
        return TRUE;
      }
      UMockdevIoctlData* urb_data = umockdev_ioctl_data_resolve(arg, 0, sizeof(usbdevfs_urb), nullptr);
      auto* urb = reinterpret_cast<usbdevfs_urb*>(urb_data->data);
      UMockdevIoctlData* buffer = umockdev_ioctl_data_resolve(urb_data, G_STRUCT_OFFSET(usbdevfs_urb, buffer),
                                                              static_cast<gsize>(urb->buffer_length), nullptr);
      ++fake.submits;
      if (urb->type != USBDEVFS_URB_TYPE_BULK) {
        umockdev_ioctl_data_unref(buffer);
        umockdev_ioctl_data_unref(urb_data);
        umockdev_ioctl_client_complete(client, -1, EINVAL);
        return TRUE;
      }
      if (urb->endpoint == 0x01) {
        std::size_t n = static_cast<std::size_t>(urb->buffer_length);
        if (fake.vanish_after && fake.out_bytes + n > *fake.vanish_after) {
          n = *fake.vanish_after - fake.out_bytes;
          fake.vanished = true;
        }
        fake.device.receive(std::string_view(reinterpret_cast<const char*>(buffer->data), n));
        fake.out_bytes += n;
        umockdev_ioctl_data_unref(buffer);
        // The cable is pulled while this URB is on the wire: what got through is reported,
        // with the status the kernel gives for a vanished device.
        urb->actual_length = static_cast<int>(n);
        urb->status = fake.vanished ? -ENODEV : 0;
        fake.completed.push_back(urb_data);
      } else if (urb->endpoint == 0x82) {
        fake.waiting_in.push_back({urb_data, buffer});
        fake.serve_in_urbs();
      } else {
        umockdev_ioctl_data_unref(buffer);
        umockdev_ioctl_data_unref(urb_data);
        umockdev_ioctl_client_complete(client, -1, EINVAL);
        return TRUE;
      }
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case USBDEVFS_REAPURB:
    case USBDEVFS_REAPURBNDELAY: {
      fake.serve_in_urbs();
      if (fake.completed.empty()) {
        umockdev_ioctl_client_complete(client, -1, fake.vanished ? ENODEV : EAGAIN);
        return TRUE;
      }
      UMockdevIoctlData* urb_data = fake.completed.front();
      fake.completed.pop_front();
      UMockdevIoctlData* ptr = umockdev_ioctl_data_resolve(arg, 0, sizeof(gpointer), nullptr);
      umockdev_ioctl_data_set_ptr(ptr, 0, urb_data);
      umockdev_ioctl_data_unref(ptr);
      umockdev_ioctl_data_unref(urb_data);
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    case USBDEVFS_DISCARDURB: {
      // libusb discards an IN URB when its timeout expires; it is then reaped with -ENOENT.
      const gulong addr = *reinterpret_cast<gulong*>(arg->data);
      for (auto it = fake.waiting_in.begin(); it != fake.waiting_in.end(); ++it) {
        if (it->urb->client_addr != addr) continue;
        ++fake.discards;
        reinterpret_cast<usbdevfs_urb*>(it->urb->data)->status = -ENOENT;
        umockdev_ioctl_data_unref(it->buffer);
        fake.completed.push_back(it->urb);
        fake.waiting_in.erase(it);
        umockdev_ioctl_client_complete(client, 0, 0);
        return TRUE;
      }
      umockdev_ioctl_client_complete(client, -1, EINVAL);
      return TRUE;
    }
    default: return FALSE;
  }
}

EncodedJob sample_job() {
  const std::string path = std::string(FOLDKIT_TEST_DATA) + "/layout/two-pieces.layout.json";
  const LayoutDocument layout = read_layout_file(path);
  Material m = load_material(std::string(FOLDKIT_SOURCE_DIR) + "/templates", "card-160gsm");
  return encode_gpgl(plan_paths(cut_job_from_layout(layout, 0, m)), *find_silhouette_model("cameo3"));
}

struct Testbed {
  UMockdevTestbed* bed = nullptr;
  UMockdevIoctlBase* handler = nullptr;
  ~Testbed() {
    if (handler) g_object_unref(handler);
    if (bed) g_object_unref(bed);
  }
};

bool add_cameo3(Testbed& t, FakeUsbPlotter& fake) {
  t.handler = umockdev_ioctl_base_new();
  g_signal_connect(t.handler, "handle-ioctl", G_CALLBACK(handle_ioctl), &fake);
  GError* error = nullptr;
  if (!umockdev_testbed_attach_ioctl(t.bed, "/dev/bus/usb/001/002", t.handler, &error)) {
    std::fprintf(stderr, "attach_ioctl: %s\n", error ? error->message : "?");
    return false;
  }
  const std::string description = std::string(
                                      "P: /devices/pci0000:00/0000:00:14.0/usb1/1-1\n"
                                      "N: bus/usb/001/002\n"
                                      "E: SUBSYSTEM=usb\n"
                                      "E: DEVTYPE=usb_device\n"
                                      "E: DEVNAME=/dev/bus/usb/001/002\n"
                                      "E: BUSNUM=001\n"
                                      "E: DEVNUM=002\n"
                                      "A: busnum=1\\n\n"
                                      "A: devnum=2\\n\n"
                                      "A: idVendor=0b4d\\n\n"
                                      "A: idProduct=112f\\n\n"
                                      "A: speed=12\\n\n"
                                      "A: bConfigurationValue=1\\n\n"
                                      "H: descriptors=") +
                                  kCameo3Descriptors + "\n";
  if (!umockdev_testbed_add_from_string(t.bed, description.c_str(), &error)) {
    std::fprintf(stderr, "add_from_string: %s\n", error ? error->message : "?");
    return false;
  }
  return true;
}

SendOptions quick() {
  SendOptions o;
  o.poll_interval = std::chrono::milliseconds(1);
  o.status_timeout = std::chrono::milliseconds(2000);
  o.fg_timeout = std::chrono::milliseconds(2000);
  return o;
}

void test_job_reaches_the_fake_cameo3() {
  Testbed t;
  t.bed = umockdev_testbed_new();
  FakeUsbPlotter fake;
  if (!add_cameo3(t, fake)) {
    ++failures;
    return;
  }
  const auto found = list_usb_plotters();
  CHECK(found.size() == 1);
  if (found.size() == 1) {
    CHECK(found[0].model && found[0].model->key == "cameo3");
    CHECK(found[0].bus == 1 && found[0].address == 2);
  }
  const EncodedJob job = sample_job();
  UsbTransport usb;
  CHECK(usb.model().key == "cameo3");
  // Chunks small enough that status polling between them is exercised several times.
  SendOptions o = quick();
  o.chunk_bytes = 128;
  const SendResult r = send_job(usb, job, o);
  std::lock_guard<std::mutex> lock(fake.mutex);
  CHECK(r.device_model == "CAMEO 3 V1.60");
  CHECK(r.bytes_sent == job.bytes.size());
  CHECK(r.chunks > 3);
  CHECK(fake.device.job_bytes() == job.bytes);
  CHECK(fake.device.inits() == 1);
  CHECK(fake.device.status_polls() == r.status_polls);
  const DecodedGpgl got = decode_gpgl(fake.device.job_bytes());
  const DecodedGpgl want = decode_gpgl(job.bytes);
  CHECK(got.strokes.size() == want.strokes.size());
  CHECK(got.strokes.size() == 6);  // 3 creases, 3 cuts of the hand-written layout's page 1
  for (std::size_t i = 0; i < std::min(got.strokes.size(), want.strokes.size()); ++i) {
    CHECK(got.strokes[i].holder == want.strokes[i].holder);
    CHECK(got.strokes[i].points.size() == want.strokes[i].points.size());
  }
  CHECK(got.ended);
  std::printf("umockdev: sent %zu bytes in %d chunks with %d status polls, %d URBs; plotter said \"%s\"\n",
              r.bytes_sent, r.chunks, r.status_polls, fake.submits, r.device_model.c_str());
}

void test_unplugged_plotter_names_the_path() {
  Testbed t;
  t.bed = umockdev_testbed_new();
  FakeUsbPlotter fake;
  fake.vanish_after = 300;  // init, FG and a few chunks in
  if (!add_cameo3(t, fake)) {
    ++failures;
    return;
  }
  const EncodedJob job = sample_job();
  UsbTransport usb;
  SendOptions o = quick();
  o.chunk_bytes = 128;
  std::size_t delivered = 0;
  try {
    send_job(usb, job, o);
    CHECK(!"send_job succeeded on an unplugged plotter");
  } catch (const SendError& e) {
    std::printf("umockdev: unplugged -> %s\n", e.what());
    CHECK(e.path().has_value());
    CHECK(std::string(e.what()).find("page 1, path") != std::string::npos);
    CHECK(std::string(e.what()).find("LIBUSB_ERROR_NO_DEVICE") != std::string::npos);
    CHECK(e.bytes_sent() < job.bytes.size());
    delivered = e.delivered();
  }
  // Plugged in again (a new device on the bus): the resumed job goes through the real libusb
  // code too, and between the two runs every stroke is cut exactly once.
  std::string first_job;
  {
    std::lock_guard<std::mutex> lock(fake.mutex);
    first_job = fake.device.job_bytes();
  }
  CHECK(first_job.substr(0, delivered) == job.bytes.substr(0, delivered));
  Testbed t2;
  t2.bed = umockdev_testbed_new();
  FakeUsbPlotter fake2;
  if (!add_cameo3(t2, fake2)) {
    ++failures;
    return;
  }
  const ResumedJob resumed = resume_job(job, delivered);
  UsbTransport usb2;
  send_job(usb2, resumed.job, o);
  std::lock_guard<std::mutex> lock(fake2.mutex);
  const DecodedGpgl first = fake.device.decoded(), second = fake2.device.decoded(), whole = decode_gpgl(job.bytes);
  std::size_t points = 0, whole_points = 0;
  for (const auto& s : first.strokes) points += s.points.size() - 1;
  for (const auto& s : second.strokes) points += s.points.size() - 1;
  for (const auto& s : whole.strokes) whole_points += s.points.size() - 1;
  std::printf(
      "umockdev: resumed at byte %zu of %zu (%zu bytes sent after replug); %zu + %zu strokes, %zu segments "
      "(whole job: %zu)\n",
      delivered, job.bytes.size(), resumed.job.bytes.size(), first.strokes.size(), second.strokes.size(), points,
      whole_points);
  CHECK(delivered > job.setup_end);
  CHECK(points == whole_points);
  CHECK(second.ended);
}

// A plotter that takes the bytes but never answers: the status read times out (libusb
// discards the IN URB), and the sender gives up after its status timeout, before any job byte.
void test_silent_plotter_times_out() {
  Testbed t;
  t.bed = umockdev_testbed_new();
  FakeUsbPlotter fake;
  fake.mute = true;
  if (!add_cameo3(t, fake)) {
    ++failures;
    return;
  }
  UsbTransport usb;
  SendOptions o = quick();
  o.status_timeout = std::chrono::milliseconds(300);
  const auto start = std::chrono::steady_clock::now();
  try {
    send_job(usb, sample_job(), o);
    CHECK(!"send_job succeeded on a plotter that never answers");
  } catch (const SendError& e) {
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("umockdev: silent plotter -> %s (after %.2f s)\n", e.what(), waited);
    CHECK(std::string(e.what()).find("did not answer a status query") != std::string::npos);
    CHECK(e.delivered() == 0);
    CHECK(waited >= 0.25 && waited < 5);
  }
  std::lock_guard<std::mutex> lock(fake.mutex);
  CHECK(fake.discards >= 1);               // the timeout went through libusb's URB discard
  CHECK(fake.device.job_bytes().empty());  // nothing of the job was sent
}

// Asking for a model that is not there names what is.
void test_missing_model_lists_what_was_found() {
  Testbed t;
  t.bed = umockdev_testbed_new();
  FakeUsbPlotter fake;
  if (!add_cameo3(t, fake)) {
    ++failures;
    return;
  }
  UsbOptions o;
  o.model = "cameo4";
  try {
    UsbTransport usb(o);
    CHECK(!"opened a cameo4 that is not there");
  } catch (const DeviceError& e) {
    std::printf("umockdev: missing model -> %s\n", e.what());
    CHECK(std::string(e.what()).find("no cameo4 found on USB; found: Silhouette Cameo 3 at 001:002") !=
          std::string::npos);
  }
}

}  // namespace

int main() {
  // umockdev_in_mock_environment() is only true after the first test bed exists.
  UMockdevTestbed* probe = umockdev_testbed_new();
  const bool mocked = umockdev_in_mock_environment();
  g_object_unref(probe);
  if (!mocked) {
    std::printf("SKIP: not running under umockdev (libumockdev-preload not active)\n");
    return 77;
  }
  try {
    test_job_reaches_the_fake_cameo3();
    test_unplugged_plotter_names_the_path();
    test_silent_plotter_times_out();
    test_missing_model_lists_what_was_found();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "exception: %s\n", e.what());
    return 1;
  }
  std::printf(failures ? "FAILED: %d checks\n" : "all checks passed\n", failures);
  return failures ? 1 : 0;
}
