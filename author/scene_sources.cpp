// The "sources" of a scene file (docs/scenes.md): named patches and authoring operations
// (thesis Chapter 4: blend 4.1–4.5, composite 4.6, loop and extend Section 4.3, crop and
// stretch Section 4.7, global flow Section 4.4, circular resampling 4.21–4.26). Each operation
// checks its keys field by field beside its own code (make_crop_source in crop.cpp, ...:
// author/source_parse.h), so an error names the field at fault; here only the references,
// the patches and the table from op name to parser.
#include <algorithm>
#include <system_error>

#include "author/circular_resample.h"
#include "author/operations.h"
#include "author/retime.h"
#include "author/scene.h"
#include "author/shot_cache.h"
#include "author/source_parse.h"
#include "author/source_recon.h"
#include "core/error.h"
#include "core/input_file.h"

namespace wc {

namespace fs = std::filesystem;

SourceBuilder::SourceBuilder(const JsonView* sources, fs::path dir) : dir_(std::move(dir)) {
  if (sources) {
    sources->expect_object();
    sources_ = std::make_unique<JsonView>(*sources);
  }
}

void SourceBuilder::build_all() {
  if (!sources_) return;
  for (auto it = sources_->raw().begin(); it != sources_->raw().end(); ++it)
    named(it.key(), *sources_);
}

PatchSourcePtr SourceBuilder::named(const std::string& name, const JsonView& where) {
  if (auto it = built_.find(name); it != built_.end()) return it->second;
  if (!sources_ || !sources_->has(name)) where.fail("no source named '" + name + "' in sources");
  for (const std::string& b : building_)
    if (b == name) where.fail("source '" + name + "' refers to itself (a cycle)");
  building_.push_back(name);
  PatchSourcePtr s = build(sources_->at(name));
  building_.pop_back();
  built_[name] = s;
  return s;
}

PatchSourcePtr SourceBuilder::ref(const JsonView& v) {
  if (v.raw().is_string()) return named(v.string(), v);
  if (v.raw().is_object()) return build(v);
  v.fail("expected a source name or a source definition {\"op\": ...}");
}

namespace {

PatchSourcePtr open_patch(const JsonView& path_view, const fs::path& dir) {
  const fs::path p = dir / path_view.string();
  std::error_code ec;
  if (!fs::exists(p, ec)) {
    // Missing: say so; any other failure (a loop of links, permission): its reason.
    if (!ec) path_view.fail("no such patch folder " + p.string());
    try {
      check_input_dir(p, "a patch folder");
    } catch (const Error& e) {
      path_view.fail(e.what());
    }
  }
  if (!fs::is_directory(p, ec)) path_view.fail(p.string() + " is not a patch folder");
  try {
    return std::make_shared<DiskPatchSource>(p);
  } catch (const Error& e) {
    path_view.fail(e.what());
  }
}

// Every operation but "patch" and "recon" (the builder's own), each parsed beside its code; the
// order is the one the unknown-operation message lists.
struct OpParser {
  const char* op;
  SourceParser parse;
};
constexpr OpParser kParsers[] = {{"crop", make_crop_source},
                                 {"stretch", make_stretch_source},
                                 {"loop", make_loop_source},
                                 {"extend", make_extend_source},
                                 {"blend", make_blend_source},
                                 {"composite", make_composite_source},
                                 {"global_flow", make_global_flow_source},
                                 {"circular", make_circular_source},
                                 {"shift", make_shift_source},
                                 {"retime", make_retime_source}};

}  // namespace

PatchSourcePtr SourceBuilder::open(const JsonView& path_view) {
  PatchSourcePtr s = open_patch(path_view, dir_);
  patch_dirs_.push_back(dir_ / path_view.string());
  return s;
}

PatchSourcePtr SourceBuilder::build(const JsonView& def) {
  PatchSourcePtr s = build_op(def);
  check_frame_memory(def, s->width(), s->height());
  return s;
}

PatchSourcePtr SourceBuilder::build_op(const JsonView& def) {
  if (def.raw().is_string()) return open(def);  // shorthand: a patch path
  def.expect_object();
  const std::string op = def.at("op").string();
  if (op == "patch") {
    def.allow_keys({"op", "path"});
    return open(def.at("path"));
  }
  if (op == "recon") {  // a video reconstructed once, then loaded (author/source_recon.h)
    const ReconSourcePlan plan = plan_recon_source(def, dir_);
    PatchSourcePtr s = open_recon_source(def, plan);
    patch_dirs_.push_back(plan.options.video);
    patch_dirs_.push_back(plan.entry);
    return s;
  }
  const auto it = std::find_if(std::begin(kParsers), std::end(kParsers),
                               [&](const OpParser& p) { return op == p.op; });
  if (it == std::end(kParsers)) {
    std::string known = "patch, recon";
    for (const OpParser& p : kParsers) known += std::string(", ") + p.op;
    def.at("op").fail("unknown operation '" + op + "' (" + known + ")");
  }
  const SourceRef refs{[this](const JsonView& v) { return ref(v); },
                       [this](const JsonView& d) {  // the per-shot cache key (shot_cache.h)
                         return shot_cache_key(d.raw(), sources_ ? &sources_->raw() : nullptr,
                                               dir_);
                       }};
  return it->parse(def, refs);
}

}  // namespace wc
