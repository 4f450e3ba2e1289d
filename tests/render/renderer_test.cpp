// Renderer contracts: image size/format, determinism, partial uploads equal full
// uploads, the mask pass, clear context errors, PNG, grids, cameras, video.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>
#include <unistd.h>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/render/compose_grid.hpp"
#include "palpebra/render/mask_label.hpp"
#include "palpebra/render/renderer.hpp"
#include "palpebra/render/video_writer.hpp"
#include "render_checks.hpp"
#include "test_scene.hpp"

using namespace palpebra;
using namespace palpebra::render;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<Renderer> make_renderer(int w, int h) {
  auto r = Renderer::create_headless(w, h);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r.value()) : nullptr;
}

Mesh posed(const Head& head, const Gaze& g) {
  Mesh m = head.mesh;
  pose_eyeballs(head.mesh, head.rig.eyeballs(), g, m);
  return m;
}

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("palpebra-render-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

// Contract: render() returns an RGB image of exactly the requested size, and
// it is a picture (many distinct colours), never a black or blank frame.
TEST(Renderer, HeadlessRenderHasRequestedSizeAndContent) {
  auto r = make_renderer(320, 200);
  ASSERT_TRUE(r);
  const Head head = make_test_scene();
  ASSERT_TRUE(r->set_mesh(head.mesh, head.rig).ok());
  const Image img = r->render(*named_camera("face", head.mesh, head.rig, 320.f / 200.f));
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 200);
  EXPECT_EQ(img.channels, 3);
  ASSERT_EQ(img.pixels.size(), 320u * 200u * 3u);
  std::set<uint32_t> colours;
  for (size_t i = 0; i < img.pixels.size(); i += 3)
    colours.insert(uint32_t(img.pixels[i]) << 16 | uint32_t(img.pixels[i + 1]) << 8 | img.pixels[i + 2]);
  EXPECT_GT(colours.size(), 500u);
}

// Contract: output is deterministic: two renders of the same state are byte-identical.
TEST(Renderer, TwoRendersAreByteIdentical) {
  auto r = make_renderer(256, 160);
  ASSERT_TRUE(r);
  const Head head = make_test_scene();
  ASSERT_TRUE(r->set_mesh(posed(head, Gaze::both(12, -8)), head.rig).ok());
  r->set_eye_gaze(Gaze::both(12, -8));
  const Camera cam = *named_camera("eyes", head.mesh, head.rig, 256.f / 160.f);
  const Image a = r->render(cam), b = r->render(cam);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(r->render_mask(cam).pixels, r->render_mask(cam).pixels);
}

// Contract: update_vertices sends only the changed vertices, in contiguous runs,
// and gives the same picture as uploading the whole posed mesh.
TEST(Renderer, PartialUpdateUploadsOnlyChangedVerticesAndMatchesFullUpload) {
  auto r = make_renderer(256, 160);
  ASSERT_TRUE(r);
  const Head head = make_test_scene();
  const Gaze g = Gaze::both(-15, 10);
  const Mesh moved = posed(head, g);
  const Camera cam = *named_camera("eyes", head.mesh, head.rig, 256.f / 160.f);

  ASSERT_TRUE(r->set_mesh(moved, head.rig).ok());
  r->set_eye_gaze(g);
  const Image full = r->render(cam);

  ASSERT_TRUE(r->set_mesh(head.mesh, head.rig).ok());
  const Image rest = r->render(cam);
  std::vector<uint32_t> changed = head.rig.eyes[0].eyeball.vertices;
  changed.insert(changed.end(), head.rig.eyes[1].eyeball.vertices.begin(), head.rig.eyes[1].eyeball.vertices.end());
  ASSERT_TRUE(r->update_vertices(moved, changed).ok());
  r->set_eye_gaze(g);
  EXPECT_EQ(r->last_upload().vertices, changed.size());
  EXPECT_LT(r->last_upload().vertices, head.mesh.vertex_count() / 2);
  EXPECT_EQ(r->last_upload().runs, 1u);  // the test scene's eyeball vertices are one contiguous block
  const Image partial = r->render(cam);
  EXPECT_NE(partial.pixels, rest.pixels);
  EXPECT_EQ(partial.pixels, full.pixels);

  // Out-of-range indices are an error, not a crash.
  const uint32_t bad[] = {uint32_t(head.mesh.vertex_count())};
  EXPECT_FALSE(r->update_vertices(moved, bad).ok());
}

// Anatomy (eyeball-only baseline): with the lids static, looking down 30° uncovers
// sclera above the iris in the pupil's column; in primary gaze the upper lid
// covers the iris's top, so no sclera shows above it.
TEST(RenderMask, LookingDownWithStaticLidsShowsScleraAboveIris) {
  auto r = make_renderer(480, 300);
  ASSERT_TRUE(r);
  const Head head = make_test_scene();
  const checks::ColumnCounts primary = checks::left_eye_column_counts(*r, head, 0);
  const checks::ColumnCounts down = checks::left_eye_column_counts(*r, head, -30);
  ASSERT_GE(primary.pupil_column, 0);
  ASSERT_GE(down.pupil_column, 0);
  EXPECT_GT(primary.iris, 20);
  EXPECT_EQ(primary.sclera_above_iris, 0);
  EXPECT_GT(down.sclera_above_iris, 10);
}

// Anatomy: an open eye shows sclera, iris and pupil in the fissure; pulling the
// upper-lid skin down over the fissure (a crude closed lid: every skin vertex of
// the eye region moved to the lower margin's height in front of the globe)
// hides them. The lead re-points this at blink = 1 of the lid engine.
TEST(RenderMask, ClosingTheLidsHidesTheEye) {
  auto r = make_renderer(480, 240);
  ASSERT_TRUE(r);
  const Head head = make_test_scene();
  const size_t open = checks::visible_eye_pixels(*r, head, head.mesh);
  Mesh closed = head.mesh;
  for (int e = 0; e < 2; ++e) {
    const EyeRig& eye = head.rig.eyes[e];
    for (size_t k = 0; k < eye.upper_margin.size(); ++k) {
      // lay the upper margin onto the lower one, a little in front of it
      const Vec3 lower = head.mesh.positions[eye.lower_margin[k]];
      closed.positions[eye.upper_margin[k]] = lower + Vec3(0, 0, 0.8f);
    }
  }
  const size_t shut = checks::visible_eye_pixels(*r, head, closed);
  EXPECT_GT(open, 2000u);
  EXPECT_LT(shut, open / 20);
}

// Contract: the cornea is see-through in the mask (iris and pupil show), and
// occlusion shells of scanned heads are hidden; a hole in the eye's surfaces
// shows the dark interior (pupil), never the back of the head.
TEST(RenderMask, CorneaIsSeeThroughAndOcclusionShellsAreHidden) {
  auto r = make_renderer(320, 200);
  ASSERT_TRUE(r);
  Head head = make_test_scene();
  const Camera cam = *named_camera("left-eye", head.mesh, head.rig, 320.f / 200.f);
  ASSERT_TRUE(r->set_mesh(head.mesh, head.rig).ok());
  const Image mask = r->render_mask(cam);
  EXPECT_GT(count_label(mask, MaskLabel::iris), 500u);
  EXPECT_GT(count_label(mask, MaskLabel::pupil), 50u);
  // Turn the iris into an "M_EyeOcclusion" shell: it must vanish from the mask.
  for (Part& p : head.mesh.parts)
    if (p.kind == PartKind::iris) p = Part{"M_EyeOcclusion", PartKind::other};
  ASSERT_TRUE(r->set_mesh(head.mesh, head.rig).ok());
  const Image hidden = r->render_mask(cam);
  EXPECT_EQ(count_label(hidden, MaskLabel::iris), 0u);
  // where the iris was, the globe's dark interior shows, labelled pupil (as in aniridia)
  EXPECT_GT(count_label(hidden, MaskLabel::pupil), count_label(mask, MaskLabel::pupil) + 500);
}

// Contract: a context that cannot be created is a clear Error naming the cause.
TEST(RendererContext, BadEglDeviceIsAClearError) {
  ::setenv("PALPEBRA_EGL_DEVICE", "not-a-device", 1);
  auto a = Renderer::create_headless(64, 64);
  ::setenv("PALPEBRA_EGL_DEVICE", "97", 1);
  auto b = Renderer::create_headless(64, 64);
  ::unsetenv("PALPEBRA_EGL_DEVICE");
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("PALPEBRA_EGL_DEVICE='not-a-device'"), std::string::npos) << a.error().message;
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("97"), std::string::npos) << b.error().message;
}

// Contract: invalid sizes are errors.
TEST(RendererContext, InvalidSizeIsAnError) {
  auto r = Renderer::create_headless(0, 100);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("0x100"), std::string::npos) << r.error().message;
}

// Contract: PNG round-trips exactly; a failed write leaves no file.
TEST(RenderImage, PngRoundTripAndNoPartialFile) {
  const fs::path dir = temp_dir("png");
  Image img(7, 5, 3);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = uint8_t(i * 37);
  ASSERT_TRUE(write_png(img, dir / "a.png").ok());
  auto back = read_png(dir / "a.png");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->width, 7);
  EXPECT_EQ(back->height, 5);
  EXPECT_EQ(back->pixels, img.pixels);
  EXPECT_FALSE(write_png(img, dir / "missing-dir" / "b.png").ok());
  EXPECT_FALSE(fs::exists(dir / "missing-dir"));
  Image bad(4, 4, 3);
  bad.pixels.resize(5);
  auto e = write_png(bad, dir / "c.png");
  ASSERT_FALSE(e.ok());
  EXPECT_FALSE(fs::exists(dir / "c.png"));
  fs::remove_all(dir);
}

// Contract: compose_grid lays panels out in columns with a gutter and draws labels.
TEST(RenderGrid, LaysOutPanelsAndDrawsLabels) {
  std::vector<Image> panels(3, Image(100, 80, 3, 128));
  auto unlabelled = compose_grid(panels, {"", "", ""}, 2);
  auto labelled = compose_grid(panels, {"eyeball-only", "palpebra", "eye-muscle"}, 2);
  ASSERT_TRUE(labelled.ok()) << labelled.error().message;
  EXPECT_EQ(labelled->width, 2 * 100 + 4);
  EXPECT_EQ(labelled->height, 2 * 80 + 4);
  EXPECT_NE(labelled->pixels, unlabelled->pixels);
  // label text is light on a darkened strip: some bright pixels in the top strip
  int bright = 0;
  for (int y = 0; y < 15; ++y)
    for (int x = 0; x < 100; ++x) bright += labelled->at(x, y, 0) > 200;
  EXPECT_GT(bright, 10);
  EXPECT_FALSE(compose_grid(panels, {"a"}, 2).ok());
  EXPECT_FALSE(compose_grid({Image(10, 10, 3), Image(11, 10, 3)}, {"a", "b"}, 2).ok());
}

// Contract: named cameras frame their subject (the left eye's centre projects
// near the image centre) and unknown names are errors listing the known ones.
TEST(RenderCamera, LeftEyeCameraCentresTheLeftEye) {
  const Head head = make_test_scene();
  for (float aspect : {16.f / 9.f, 1.f, 0.5f}) {
    auto cam = named_camera("left-eye", head.mesh, head.rig, aspect);
    ASSERT_TRUE(cam.ok());
    const Eigen::Vector4f c = cam->projection(aspect) * cam->view() *
                              head.rig.eyes[0].eyeball.centre.homogeneous();
    EXPECT_NEAR(c.x() / c.w(), 0.0, 0.05);
    EXPECT_NEAR(c.y() / c.w(), 0.0, 0.15);
    EXPECT_GT(cam->position.x(), -1.0f);  // it looks at +X, the head's own left eye
  }
  auto bad = named_camera("profile", head.mesh, head.rig, 1.f);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("three-quarter"), std::string::npos);
}

// Contract: the video writer produces a finished file through ffmpeg and leaves
// no temporary file; a missing ffmpeg or an odd size is a clear error.
TEST(RenderVideo, WritesH264OrSaysWhyNot) {
  const fs::path dir = temp_dir("video");
  VideoOptions missing;
  missing.ffmpeg = "/nonexistent/ffmpeg";
  auto m = VideoWriter::open(dir / "x.mp4", 64, 48, missing);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("ffmpeg"), std::string::npos);
  EXPECT_FALSE(VideoWriter::open(dir / "x.mp4", 63, 48).ok());
  if (find_program("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not installed";
  VideoOptions o;
  o.preset = "ultrafast";
  auto w = VideoWriter::open(dir / "out.mp4", 64, 48, o);
  ASSERT_TRUE(w.ok()) << w.error().message;
  for (int f = 0; f < 6; ++f) ASSERT_TRUE((*w)->write(Image(64, 48, 3, uint8_t(f * 40))).ok());
  EXPECT_FALSE((*w)->write(Image(32, 48, 3)).ok());  // wrong size: an error, the frame is not sent
  EXPECT_FALSE(fs::exists(dir / "out.mp4"));          // nothing at the destination until close()
  ASSERT_TRUE((*w)->close().ok());
  EXPECT_EQ((*w)->frames(), 6);
  EXPECT_GT(fs::file_size(dir / "out.mp4"), 100u);
  {  // abandoned without close(): no file, no temporary
    auto a = VideoWriter::open(dir / "abandoned.mp4", 64, 48, o);
    ASSERT_TRUE(a.ok());
    ASSERT_TRUE((*a)->write(Image(64, 48, 3)).ok());
  }
  EXPECT_FALSE(fs::exists(dir / "abandoned.mp4"));
  int files = 0;
  for (auto& e : fs::directory_iterator(dir)) { (void)e; ++files; }
  EXPECT_EQ(files, 1);  // no temporary or log left
  fs::remove_all(dir);
}

// Contract: PNG sequences number their frames.
TEST(RenderVideo, PngSequenceNumbersFrames) {
  const fs::path dir = temp_dir("seq");
  auto s = PngSequenceWriter::open(dir / "frames");
  ASSERT_TRUE(s.ok());
  ASSERT_TRUE(s->write(Image(4, 4, 3)).ok());
  ASSERT_TRUE(s->write(Image(4, 4, 3)).ok());
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00000.png"));
  EXPECT_TRUE(fs::exists(dir / "frames" / "frame_00001.png"));
  fs::remove_all(dir);
}
