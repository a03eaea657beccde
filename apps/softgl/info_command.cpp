// `softgl info`: what a model file holds.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "render_options.hpp"
#include "softgl/mesh.hpp"

namespace softgl::cli {

namespace {

void print_vec3(const char* label, const glm::vec3& v) {
  std::printf("%s%g, %g, %g\n", label, static_cast<double>(v.x), static_cast<double>(v.y),
              static_cast<double>(v.z));
}

int run_info(const std::string& path, const ImportArguments& import) {
  const Model model = load_model(path, import_options(import));
  for (const std::string& warning : model.warnings)
    std::cerr << "softgl: warning: " << warning << "\n";
  const Bounds b = model.bounds();
  std::printf("file       %s\nmeshes     %zu\nvertices   %zu\ntriangles  %zu\n", path.c_str(),
              model.meshes.size(), model.vertex_count(), model.triangle_count());
  print_vec3("bounds min ", b.min);
  print_vec3("bounds max ", b.max);
  std::printf("materials\n");
  for (const Mesh& m : model.meshes) {
    const glm::vec4& d = m.material.diffuse;
    std::printf("  %-24s %-20s diffuse %.3f, %.3f, %.3f  shininess %g  %zu triangles%s\n",
                m.name.empty() ? "(unnamed mesh)" : m.name.c_str(),
                m.material_name.empty() ? "(default)" : m.material_name.c_str(),
                static_cast<double>(d.r), static_cast<double>(d.g), static_cast<double>(d.b),
                static_cast<double>(m.material.shininess), m.triangle_count(),
                m.colors.empty() ? "" : "  vertex colours");
  }
  return 0;
}

}  // namespace

Command add_info_command(CLI::App& parent) {
  auto model = std::make_shared<std::string>();
  auto import = std::make_shared<ImportArguments>();
  CLI::App* cmd = parent.add_subcommand(
      "info", "Describe a model file: vertices, triangles, bounds, materials");
  cmd->add_option("model", *model, "Model file")->required();
  add_import_options(*cmd, *import);
  return {cmd, [model, import] { return run_info(*model, *import); }};
}

}  // namespace softgl::cli
