// The same GL program drawn by Mesa's llvmpipe (through libOSMesa) and by softgl (through
// libsoftgl_osmesa): the pictures must agree within the thresholds below, and the logs of
// glGetError codes and integer queries must be identical. Failing comparisons leave the two
// pictures and their difference in build/test-output/gl/ for a person to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "output/image_compare.hpp"
#include "softgl/framebuffer.hpp"
#include "softgl/image.hpp"

namespace {

namespace fs = std::filesystem;

using Picture = softgl::output::RawPicture;

Picture read_picture(const fs::path& path) {
  return softgl::output::read_raw_picture(path).value_or(Picture{});
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

softgl::Framebuffer to_framebuffer(const Picture& p) {
  softgl::Framebuffer fb(p.width, p.height);
  std::memcpy(fb.color_data(), p.rgba.data(), p.rgba.size());
  return fb;
}

// The difference, amplified so that one unit shows: |a - b| * 32 per channel, opaque.
softgl::Framebuffer difference(const Picture& a, const Picture& b) {
  Picture d = a;
  for (std::size_t i = 0; i < d.rgba.size(); ++i) {
    d.rgba[i] = (i % 4 == 3)
                    ? 255
                    : std::uint8_t(std::min(255, 32 * std::abs(int(a.rgba[i]) - int(b.rgba[i]))));
  }
  return to_framebuffer(d);
}

struct Program {
  const char* name;
  double min_within_2;  // share of pixels within 2/255 per channel
  double min_psnr;      // dB
};

// Thresholds: a little below what was measured (docs/GL.md lists the measurements). Mesa's own
// two software drivers agree on 99.7-100% of pixels for filled scenes and 98-99% for lines.
const Program kPrograms[] = {
    {"clear_viewport", 0.999, 45.0},
    {"smooth_triangle", 0.997, 40.0},
    {"depth_quads", 0.997, 35.0},
    {"cull_front_face", 0.997, 35.0},
    {"flat_provoking", 0.997, 35.0},
    {"lighting", 0.997, 40.0},
    {"matrices", 0.997, 35.0},
    {"arrays_vbo", 0.997, 35.0},
    {"element_buffer_updates", 0.997, 35.0},
    {"display_lists", 0.997, 35.0},
    {"errors", 0.999, 45.0},
    {"read_pixels", 0.997, 35.0},
    {"buffers", 0.997, 35.0},
    {"lines_points", 0.98, 25.0},
    {"state_queries", 0.999, 45.0},
    {"color_types", 0.997, 35.0},
    {"clipping", 0.997, 35.0},
    {"normals_scale", 0.997, 35.0},
    {"contexts", 0.999, 45.0},
    {"attrib", 0.999, 45.0},
    {"clipped_quad", 0.997, 35.0},
    {"fragment_ops", 0.975, 20.0},  // gaps: docs/GL.md
    {"polygon_mode", 0.997, 30.0},
    {"quad_split", 0.997, 35.0},
    {"gears", 0.997, 30.0},
    {"fog", 0.997, 30.0},
    {"clip_planes", 0.997, 30.0},
    {"blend_buffers", 0.997, 35.0},
    {"texture_filters", 0.997, 40.0},
    {"texture_env", 0.997, 35.0},
    {"texture_sphere", 0.997, 35.0},
    {"texture_lines", 0.98, 25.0},  // line rasterization, as lines_points
};

class Differential : public ::testing::TestWithParam<Program> {};

// Mesa's llvmpipe, one thread. Under `make test-sanitize` the programs are built with ASan,
// whose leak checker would report Mesa's own allocations (libOSMesa frees some of its
// context only at exit): leak checking is off for the Mesa runs only, never for softgl's.
constexpr const char* kMesaEnvironment =
    "GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1 ASAN_OPTIONS=detect_leaks=0";

// Runs `program picture log` with `environment` in front; streams, not string concatenation,
// because GCC 12's -Wrestrict misfires on chains of std::string operator+.
int run(const char* environment, const fs::path& program, const fs::path& picture,
        const fs::path& log) {
  std::ostringstream command;
  command << environment << ' ' << program << ' ' << picture << ' ' << log;
  return std::system(command.str().c_str());
}

TEST_P(Differential, AgreesWithMesa) {
  const Program& program = GetParam();
  const fs::path bin = SOFTGL_GL_PROGRAMS_DIR;
  const fs::path out = fs::path(SOFTGL_TEST_OUTPUT_DIR) / "gl";
  fs::create_directories(out);
  const std::string name = program.name;
  const fs::path mesa_pic = out / (name + ".mesa.img"), mesa_log = out / (name + ".mesa.log");
  const fs::path soft_pic = out / (name + ".softgl.img"), soft_log = out / (name + ".softgl.log");
  // llvmpipe, one thread: Mesa's reference rasterizer, deterministic.
  ASSERT_EQ(run(kMesaEnvironment, bin / "mesa" / name, mesa_pic, mesa_log), 0);
  ASSERT_EQ(run("", bin / "softgl" / name, soft_pic, soft_log), 0);

  EXPECT_EQ(read_text(soft_log), read_text(mesa_log)) << "glGetError / query logs differ";
  const Picture mesa = read_picture(mesa_pic), soft = read_picture(soft_pic);
  ASSERT_FALSE(mesa.rgba.empty());
  ASSERT_EQ(soft.width, mesa.width);
  ASSERT_EQ(soft.height, mesa.height);
  ASSERT_EQ(soft.rgba.size(), mesa.rgba.size());
  const softgl::output::Agreement a = softgl::output::compare_pictures(mesa, soft);
  std::printf("[gl] %-16s within 2/255: %.4f%%  PSNR: %.1f dB\n", program.name, 100.0 * a.within_2,
              a.psnr);
  const bool pass = a.within_2 >= program.min_within_2 && a.psnr >= program.min_psnr;
  EXPECT_GE(a.within_2, program.min_within_2);
  EXPECT_GE(a.psnr, program.min_psnr);
  if (!pass || std::getenv("SOFTGL_GL_WRITE_PNG")) {
    softgl::write_png(to_framebuffer(mesa), out / (name + ".mesa.png"));
    softgl::write_png(to_framebuffer(soft), out / (name + ".softgl.png"));
    softgl::write_png(difference(mesa, soft), out / (name + ".diff.png"));
  }
}

INSTANTIATE_TEST_SUITE_P(Programs, Differential, ::testing::ValuesIn(kPrograms),
                         [](const auto& info) { return std::string(info.param.name); });

// Every program in tests/gl/programs is in the table above (so none is built but not run).
TEST(Differential, EveryProgramIsCompared) {
  std::size_t built = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SOFTGL_GL_PROGRAMS_DIR) / "softgl")) {
    if (!entry.is_regular_file()) continue;
    ++built;
    bool listed = false;
    for (const Program& p : kPrograms) listed = listed || entry.path().filename() == p.name;
    EXPECT_TRUE(listed) << entry.path().filename() << " is built but not compared";
  }
  EXPECT_EQ(built, std::size(kPrograms));
}

}  // namespace
