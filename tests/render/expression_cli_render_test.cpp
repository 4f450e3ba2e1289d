// `palpebra render` with a valid `--au` and a valid `--emotion` (issue #9):
// exit 0, and the picture differs from the neutral one, in the brows and
// around the eye (the muscles act there), not over the lower face. The eye's
// rows come from the neutral render's part mask (--mask).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "../cli/cli_support.hpp"
#include "palpebra/render/image.hpp"

using namespace palpebra;
namespace fs = std::filesystem;

namespace {

struct Rendered {
  int exit_code = -1;
  std::string err;
  render::Image image;
};

Rendered render_with(const std::string& expression, const std::string& name, const std::string& extra = "") {
  const fs::path out = test::cli_scratch(name + "_" + std::to_string(::getpid()) + ".png");
  const auto r = test::run_cli("render --head builtin --camera face --size 320x240 " + expression + " " + extra + " --out '" +
                               out.string() + "'");
  Rendered x;
  x.exit_code = r.exit_code;
  x.err = r.err;
  if (r.exit_code == 0) {
    auto img = render::read_png(out);
    EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().message);
    if (img.ok()) x.image = std::move(*img);
  }
  return x;
}

// Rows of the neutral mask that show the eye (sclera white or iris blue).
struct Rows {
  int top = 1 << 30, bottom = -1;
};
Rows eye_rows(const render::Image& mask) {
  Rows r;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) {
      const bool sclera = mask.at(x, y, 0) == 245 && mask.at(x, y, 1) == 245;
      const bool iris = mask.at(x, y, 0) == 40 && mask.at(x, y, 2) == 220;
      if (sclera || iris) r.top = std::min(r.top, y), r.bottom = std::max(r.bottom, y);
    }
  return r;
}

struct Change {
  size_t pixels = 0, in_band = 0;
  double mean_row = 0;
};
// Pixels where any channel differs by more than 8, and how many of them lie in
// the rows [top, bottom].
Change changed(const render::Image& a, const render::Image& b, int top, int bottom) {
  Change c;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a.at(x, y, k)) - int(b.at(x, y, k))));
      if (d <= 8) continue;
      ++c.pixels;
      c.mean_row += y;
      if (y >= top && y <= bottom) ++c.in_band;
    }
  if (c.pixels) c.mean_row /= double(c.pixels);
  return c;
}

}  // namespace

TEST(ExpressionCliRender, ValidAuAndEmotionChangeTheBrowAndEyeRegion) {
  const fs::path mask = test::cli_scratch("expr_neutral_mask_" + std::to_string(::getpid()) + ".png");
  const Rendered neutral = render_with("", "expr_neutral", "--mask '" + mask.string() + "'");
  ASSERT_EQ(neutral.exit_code, 0) << neutral.err;
  auto m = render::read_png(mask);
  ASSERT_TRUE(m.ok()) << m.error().message;
  const Rows eye = eye_rows(*m);
  ASSERT_GE(eye.bottom, eye.top) << "the neutral face shows the eyes";
  // The band of the brows and lids: from the eye's bottom row up by three
  // eye heights plus a tenth of the picture (the brow sits about 19 mm above
  // the eye centre, the frontalis fibres above it).
  const int eye_h = eye.bottom - eye.top + 1;
  const int top = std::max(0, eye.top - 3 * eye_h - neutral.image.height / 10), bottom = eye.bottom + eye_h;
  for (const char* expr : {"--au 1:1,2:1,4L:0.5", "--au 5:1", "--emotion surprise:0.8", "--emotion anger"}) {
    const Rendered r = render_with(expr, "expr_posed");
    ASSERT_EQ(r.exit_code, 0) << expr << "\n" << r.err;
    ASSERT_EQ(r.image.width, neutral.image.width);
    const Change c = changed(neutral.image, r.image, top, bottom);
    std::printf("%-24s %zu pixels changed, %.1f%% in rows %d-%d (eye %d-%d), mean row %.1f\n", expr, c.pixels,
                100.0 * double(c.in_band) / double(std::max<size_t>(1, c.pixels)), top, bottom, eye.top, eye.bottom,
                c.mean_row);
    EXPECT_GT(c.pixels, 100u) << expr;
    EXPECT_GE(double(c.in_band), 0.9 * double(c.pixels)) << expr;
  }
}
