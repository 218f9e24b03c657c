#include "scalp_tools/hair_textures_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "gl/hair_textures.h"

namespace hairlod {

void add_hair_textures_command(CLI::App& app) {
  struct Options {
    std::string out;
    HairTextureParams params;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "hair-textures",
      "Write the generated hair textures that clusters and strips embed: DIR/hair_texture.png\n"
      "(about 30 strands, alpha between them) and DIR/hair_normal_map.png (tangent space).");
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--strands", o->params.strands, "Strands across the texture")->check(CLI::Range(1, 200))->capture_default_str();
  cmd->add_option("--seed", o->params.seed, "Seed")->capture_default_str();
  cmd->callback([o] {
    const HairTextures t = make_hair_textures(o->params);
    const std::filesystem::path dir(o->out);
    write_png(dir / "hair_texture.png", t.base_colour);
    write_png(dir / "hair_normal_map.png", t.normal);
    std::printf("wrote %s/hair_texture.png and hair_normal_map.png (%dx%d)\n", o->out.c_str(), t.base_colour.width,
                t.base_colour.height);
  });
}

}  // namespace hairlod
