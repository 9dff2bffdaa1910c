// Headless frames (render/scenes.hpp), DISPLAY unset: particles at known
// positions are drawn in their colour at their pixels, with the
// background elsewhere; a porosity field with a known circular bubble
// gets its outline at the bubble's radius. Where the bed is in the image
// is measured from the drawn walls, not taken from the layout code; the
// expected colours are viridis from matplotlib's published table.
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "render/colour_maps.hpp"
#include "render/png_file.hpp"
#include "render/scenes.hpp"
#include "tests/render/render_test_support.hpp"

using namespace bubblebed::render;
using namespace bubblebed::render::test;

namespace {

constexpr double kW = 0.09, kH = 0.5;
// matplotlib _viridis_data[0], [128] and [255], times 255.
const Rgb kViridis0 = {68, 1, 84};
const Rgb kViridisHalf = {33, 145, 140};
const Rgb kViridis1 = {253, 231, 37};
const Rgb kWhite = {255, 255, 255};

struct FewParticles {
  // Three discs of 6 mm (about 8 px across): slow, half, fast.
  std::vector<double> x = {0.02, 0.045, 0.07}, y = {0.05, 0.2, 0.4};
  std::vector<double> vx = {0.0, 0.3, 0.0}, vy = {0.0, -0.4, 2.0};  // 0, 0.5, >1 m/s
  ParticleFrame frame() const {
    return ParticleFrame{0.5, 3, 6e-3, kW, kH, x.data(), y.data(), vx.data(), vy.data()};
  }
};

}  // namespace

TEST(Scenes, ParticlesHaveTheirColourAtTheirPixelsAndBackgroundElsewhere) {
  const auto dir = fresh_dir("scenes_particles");
  const FewParticles p;
  SceneOptions o;  // 1280 x 720, speed 0..1 m/s
  SceneRenderer renderer(Scene::particles, o, kW, kH);
  const std::string path = (dir / "three_particles.png").string();
  const ParticleFrame frame = p.frame();
  const FrameTiming t = renderer.render_png(&frame, nullptr, path);
  std::printf("render %.1f ms (first frame), read-back %.1f ms, png %.1f ms\n", t.render_ms,
              t.readback_ms, t.encode_ms);
  int w = 0, h = 0;
  const std::vector<std::uint8_t> rgb = read_png(path, w, h);
  ASSERT_EQ(w, 1280);
  ASSERT_EQ(h, 720);

  const MeasuredBed bed = measure_bed(rgb, w, h, h / 2);
  const double ppm = bed.pixels_per_metre(kH);
  std::printf("walls at x = %.0f, %.0f px, floor at y = %.0f px, top at %.0f px: %.1f px/m\n",
              bed.left, bed.right, bed.floor, bed.top, ppm);
  EXPECT_NEAR(bed.right - bed.left, kW * ppm, 1.0);
  ASSERT_GT(ppm, 1000.0);  // the bed fills most of the height

  const Rgb expected[3] = {kViridis0, kViridisHalf, kViridis1};
  const double r_px = 0.5 * 6e-3 * ppm;
  for (int k = 0; k < 3; ++k) {
    const double cx = bed.left + p.x[k] * ppm, cy = bed.floor + p.y[k] * ppm;
    // Pixels well inside the disc (to 0.6 r) are the particle's colour...
    for (double f : {0.0, 0.6}) {
      for (double a = 0.0; a < 2.0 * M_PI; a += M_PI / 4) {
        const int col = static_cast<int>(cx + f * r_px * std::cos(a));
        const int row = h - 1 - static_cast<int>(cy + f * r_px * std::sin(a));
        EXPECT_TRUE(near(pixel(rgb, w, col, row), expected[k], 6))
            << "particle " << k << " at " << col << ", " << row;
      }
    }
    // ...and beyond its rim (1.5 r) the background.
    for (double a = 0.0; a < 2.0 * M_PI; a += M_PI / 4) {
      const int col = static_cast<int>(cx + 1.5 * r_px * std::cos(a));
      const int row = h - 1 - static_cast<int>(cy + 1.5 * r_px * std::sin(a));
      EXPECT_EQ(pixel(rgb, w, col, row), kWhite) << "around particle " << k;
    }
  }
  // Background inside the bed, away from the particles.
  for (double y : {0.1, 0.3, 0.45}) {
    const int col = static_cast<int>(bed.left + 0.03 * ppm);
    const int row = h - 1 - static_cast<int>(bed.floor + y * ppm);
    EXPECT_EQ(pixel(rgb, w, col, row), kWhite) << "y = " << y;
  }
}

// Two spheres of 6 mm whose discs overlap by half a diameter: the one nearer
// the front plate (larger z) covers the other where they overlap, whichever
// is stored first.
TEST(Scenes, ASphereNearerTheFrontPlateCoversTheOneBehind) {
  const auto dir = fresh_dir("scenes_spheres");
  SceneOptions o;  // speed 0..1 m/s: still is viridis 0, fast viridis 1
  SceneRenderer renderer(Scene::particles, o, kW, kH);
  for (int order = 0; order < 2; ++order) {
    // sphere 0 at rest at the back, sphere 1 fast at the front
    std::vector<double> x = {0.045, 0.048}, y = {0.2, 0.2}, z = {0.002, 0.006};
    std::vector<double> vx = {0.0, 0.0}, vy = {0.0, 0.0}, vz = {0.0, 2.0};
    if (order == 1)
      for (auto* v : {&x, &y, &z, &vx, &vy, &vz}) std::swap((*v)[0], (*v)[1]);
    ParticleFrame f{0.5, 2, 6e-3, kW, kH, x.data(), y.data(), vx.data(), vy.data()};
    f.z = z.data();
    f.vz = vz.data();
    const std::string path = (dir / ("two_spheres_" + std::to_string(order) + ".png")).string();
    renderer.render_png(&f, nullptr, path);
    int w = 0, h = 0;
    const std::vector<std::uint8_t> rgb = read_png(path, w, h);
    const MeasuredBed bed = measure_bed(rgb, w, h, h / 2);
    const double ppm = bed.pixels_per_metre(kH);
    const int row = h - 1 - static_cast<int>(bed.floor + 0.2 * ppm);
    const auto at = [&](double xm) {
      return pixel(rgb, w, static_cast<int>(bed.left + xm * ppm), row);
    };
    EXPECT_TRUE(near(at(0.0465), kViridis1, 6)) << "the overlap, order " << order;
    EXPECT_TRUE(near(at(0.0425), kViridis0, 6)) << "the back sphere's own part, order " << order;
    EXPECT_TRUE(near(at(0.0505), kViridis1, 6)) << "the front sphere's own part, order " << order;
  }
}

TEST(Scenes, BubbleOutlineLiesAtTheBubbleRadius) {
  const auto dir = fresh_dir("scenes_bubble");
  // 1 mm cells (about 1.3 px); eps = 0.95 inside R = 20 mm of (45, 150) mm, 0.45 outside.
  const int nx = 90, ny = 500;
  const double dx = kW / nx, dy = kH / ny, xc = 0.045, yc = 0.15, radius = 0.02;
  std::vector<double> eps(nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      eps[i + nx * j] = std::hypot((i + 0.5) * dx - xc, (j + 0.5) * dy - yc) < radius ? 0.95 : 0.45;
  FieldFrame f{0.25, nx, ny, dx, dy, eps.data()};
  const std::string path = (dir / "bubble.png").string();
  render_porosity_png(f, SceneOptions{}, path);
  int w = 0, h = 0;
  const std::vector<std::uint8_t> rgb = read_png(path, w, h);
  const MeasuredBed bed = measure_bed(rgb, w, h, 100);
  const double ppm = bed.pixels_per_metre(kH);
  const double cx = bed.left + xc * ppm, cy = bed.floor + yc * ppm, r_px = radius * ppm;

  // The outline is red; viridis has no red. Inside the bed: the key beside
  // it has a red line of its own.
  int count = 0, sectors = 0;
  double worst = 0.0;
  for (int row = 0; row < h; ++row)
    for (int col = static_cast<int>(bed.left); col < bed.right; ++col) {
      const Rgb p = pixel(rgb, w, col, row);
      if (!(p[0] > 150 && p[1] < 100 && p[2] < 100)) continue;
      const double dxp = col + 0.5 - cx, dyp = (h - 1 - row) + 0.5 - cy;
      const double d = std::hypot(dxp, dyp);
      worst = std::max(worst, std::abs(d - r_px));
      sectors |= 1 << static_cast<int>(8.0 * (std::atan2(dyp, dxp) + M_PI) / (2.0 * M_PI)) % 8;
      ++count;
    }
  std::printf("%d outline pixels, R = %.1f px, worst |distance - R| = %.2f px\n", count, r_px,
              worst);
  EXPECT_GT(count, 2.0 * M_PI * r_px);  // a closed ring, about 2 px wide
  EXPECT_EQ(sectors, 0xff);             // all around the centre
  EXPECT_LE(worst, 2.0);                // within two pixels of the radius
}

TEST(Scenes, CombinedSceneHasTwoBeds) {
  const auto dir = fresh_dir("scenes_combined");
  const FewParticles p;
  std::vector<double> eps(20 * 108, 0.45);
  FieldFrame f{0.5, 20, 108, kW / 20, kH / 108, eps.data()};
  const std::string path = (dir / "combined.png").string();
  render_combined_png(p.frame(), f, SceneOptions{}, path);
  int w = 0, h = 0;
  const std::vector<std::uint8_t> rgb = read_png(path, w, h);
  // A row below the colour bars (and their dark labels).
  const int row = h - 60;
  const MeasuredBed left = measure_bed(rgb, w, h, row);
  const MeasuredBed right = measure_bed(rgb, w, h, row, static_cast<int>(left.right) + 30);
  ASSERT_LT(right.right, w) << "no second bed";
  EXPECT_NEAR(right.right - right.left, left.right - left.left, 1.0);  // one scale
  EXPECT_EQ(right.floor, left.floor);
  // The porosity bed is filled with viridis at 0.45 (on 0.4..1) between its walls.
  const Rgb fill = pixel(rgb, w, static_cast<int>(right.left) + 10, row);
  std::printf("porosity 0.45 drawn as %d %d %d\n", fill[0], fill[1], fill[2]);
  EXPECT_TRUE(near(fill, {72, 31, 112}, 6));  // _viridis_data[21]: 0.45 on 0.4..1
}

TEST(Scenes, RejectsAFrameWithoutWhatTheSceneNeeds) {
  SceneRenderer renderer(Scene::combined, SceneOptions{}, kW, kH);
  const FewParticles p;
  const ParticleFrame frame = p.frame();
  EXPECT_THROW(renderer.render(&frame, nullptr), std::invalid_argument);
  ParticleFrame no_velocity = p.frame();
  no_velocity.vx = no_velocity.vy = nullptr;
  SceneRenderer particles(Scene::particles, SceneOptions{}, kW, kH);
  EXPECT_THROW(particles.render(&no_velocity, nullptr), std::invalid_argument);
}

// A renderer made and used on a worker thread (its own OSMesa context,
// current on that thread) draws the same frame as one on the main thread:
// rendering can run beside the solver on copied frame data.
TEST(Scenes, RendersTheSameFrameOnAWorkerThread) {
  const FewParticles p;
  const ParticleFrame frame = p.frame();
  SceneRenderer main_renderer(Scene::particles, SceneOptions{}, kW, kH);
  main_renderer.render(&frame, nullptr);
  std::vector<std::uint8_t> worker_rgb;
  std::thread worker([&] {
    SceneRenderer renderer(Scene::particles, SceneOptions{}, kW, kH);
    renderer.render(&frame, nullptr);
    worker_rgb = renderer.rgb();
  });
  worker.join();
  EXPECT_TRUE(worker_rgb == main_renderer.rgb());
  // And the main thread's renderer still works after the worker's context is gone.
  main_renderer.render(&frame, nullptr);
  EXPECT_TRUE(worker_rgb == main_renderer.rgb());
}

// The colour of a NaN (a particle the guards are about to stop) is that of
// 0, with no undefined float-to-int conversion (UBSan); the ends
// are matplotlib's.
TEST(Scenes, ViridisEndsAreMatplotlibsAndNaNIsTheLowEnd) {
  double lo[3], nan[3], hi[3];
  viridis(-3.0, lo);
  viridis(NAN, nan);
  viridis(7.0, hi);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(nan[c], lo[c]);
    EXPECT_NEAR(255.0 * lo[c], kViridis0[c], 0.5);
    EXPECT_NEAR(255.0 * hi[c], kViridis1[c], 0.5);
  }
}
