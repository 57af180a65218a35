#include "render_cmd.h"

#include "cli_paths.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace plbcli {

namespace {

struct Bar {
  bool tty = false, quiet = false;
  std::string last;
  int last_pct = -1;
};

// Draws "[#####     ]  42% stage" on a terminal; elsewhere one line per new stage.
int progress(void* user, const char* stage, double f) {
  Bar& b = *static_cast<Bar*>(user);
  if (b.quiet) return 1;
  const int pct = int(f * 100 + 0.5);
  if (b.tty) {
    if (pct == b.last_pct && b.last == stage) return 1;
    const int fill = pct * 30 / 100;
    std::fprintf(stderr, "\r[%.*s%*s] %3d%% %-40.40s", fill, "##############################", 30 - fill, "", pct, stage);
    std::fflush(stderr);
  } else if (b.last != stage) {
    std::fprintf(stderr, "render: %3d%% %s\n", pct, stage);
  }
  b.last = stage;
  b.last_pct = pct;
  return 1;
}

// "; built N OpenCL programs in S s beside the stages", where the render built any.
std::string builds_text(const plumbago::RenderReport& rep) {
  if (!rep.programsBuilt) return "";
  char t[128];
  std::snprintf(t, sizeof t, "; built %llu OpenCL program%s in %.2f s beside the stages",
                (unsigned long long)rep.programsBuilt, rep.programsBuilt == 1 ? "" : "s", rep.buildSeconds);
  return t;
}

}  // namespace

void run_render(const plumbago::Device& dev, const RenderOptions& o) {
  Bar bar;
  bar.tty = isatty(2);
  bar.quiet = o.quiet;
  plumbago::RenderOptions opt;
  opt.paperSize = o.size;
  opt.paperMm = o.paper_mm;
  opt.dpi = o.dpi;
  opt.seed = o.seed;
  opt.framesDir = o.frames.empty() ? nullptr : o.frames.c_str();
  opt.up = o.up.empty() ? nullptr : o.up.c_str();
  opt.progress = progress;
  opt.progressUserPtr = &bar;
  plumbago::StrokeSet strokes;
  if (!o.out.svg.empty()) opt.record(strokes);
  plumbago::RenderReport rep;
  const auto end_bar = [&] {
    if (bar.tty && !o.quiet) std::fprintf(stderr, "\n");
  };
  plumbago::Paper paper;
  try {
    paper = plumbago::render_scene(dev, o.input, &opt, &rep);
  } catch (...) {
    end_bar();
    throw;
  }
  end_bar();
  save_scan(paper, plumbago::render_output(paper, rep), rep.outputWidth, rep.outputHeight, o.output, o.out);
  save_strokes(strokes, paper, o.out);
  if (rep.notices && *rep.notices && !o.quiet) std::fprintf(stderr, "render: note: %s", rep.notices);
  if (!o.quiet)
    std::fprintf(stderr,
                 "render: wrote %s (%dx%d px, %.1f px/mm) of a paper of %.1f x %.1f mm in %dx%d cells (%.2f per mm): %llu faces, %llu edges; visible %llu faces in %llu regions, %llu edges; "
                 "%llu outline + %llu shading dabs; visibility %.2f s, charts %.2f s, outline %.2f s, shading %.2f s, "
                 "total %.2f s on %s%s\n",
                 o.output.c_str(), rep.outputWidth, rep.outputHeight, rep.outputPixelsPerMm, rep.paperWidthMm,
                 rep.paperHeightMm, rep.width, rep.height, rep.cellsPerMm, (unsigned long long)rep.faces, (unsigned long long)rep.edges,
                 (unsigned long long)rep.visibleFaces, (unsigned long long)rep.visibleRegions,
                 (unsigned long long)rep.visibleEdges, (unsigned long long)rep.outlineDabs,
                 (unsigned long long)rep.shadingDabs, rep.visibilitySeconds, rep.chartSeconds, rep.outlineSeconds,
                 rep.shadingSeconds, rep.totalSeconds, dev.string("name").c_str(), builds_text(rep).c_str());
  if (!o.quiet && rep.areaToneCount) {
    // how near the drawing came to the tones the lighting asks for (per area in --report)
    double worst = 0, sum = 0;
    uint64_t cells = 0;
    for (uint64_t i = 0; i < rep.areaToneCount; ++i) {
      const PlbAreaTone& a = rep.areaTones[i];
      if (a.cells >= 1000) worst = std::fmax(worst, std::fabs(a.achieved - a.target));  // thin areas are outline
      sum += double(a.cells) * std::fabs(a.achieved - a.target), cells += a.cells;
    }
    std::fprintf(stderr, "render: tone of %llu areas against their targets: mean difference %.3f, largest %.3f (areas of 1000 cells or more)\n",
                 (unsigned long long)rep.areaToneCount, cells ? sum / double(cells) : 0.0, worst);
  }
  if (!o.report.empty()) {
    // the library's report, with what only the command line knows
    nlohmann::json j = nlohmann::json::parse(rep.json());
    j["scene"] = o.input;
    j["device"] = dev.string("name");
    plumbago::write_file(o.report, j.dump(2) + "\n");
  }
}

void run_chart(const plumbago::Device& dev, const std::string& scene, int step, const std::string& image, bool quiet) {
  std::string table;
  if (step > 0) {
    try {
      table = plumbago::tone_chart(dev, scene, step - 1, image);  // the library counts from 0
    } catch (const plumbago::ApiError& e) {
      if (e.code() == plumbago::ErrorCode::InvalidOperation)
        throw UsageError("--step", "step " + std::to_string(step) + " of '" + scene + "' does no shading, so it has no tone chart");
      if (e.code() == plumbago::ErrorCode::OutOfRange && std::string(e.what()).find("has no step") != std::string::npos)
        throw UsageError("--step", "'" + scene + "' has no step " + std::to_string(step) + " (steps count from 1)");
      throw;
    }
  } else {
    // the first step that shades: the library says which do not (and when the steps run out)
    for (int s = 0; table.empty(); ++s) {
      try {
        table = plumbago::tone_chart(dev, scene, s, image);
        step = s + 1;
      } catch (const plumbago::ApiError& e) {
        if (e.code() == plumbago::ErrorCode::InvalidOperation) continue;  // this step does no shading
        if (s > 0 && e.code() == plumbago::ErrorCode::OutOfRange && std::string(e.what()).find("has no step") != std::string::npos)
          throw std::runtime_error("'" + scene + "': no step shades, so no step has a tone chart");
        throw;
      }
    }
  }
  std::fputs(table.c_str(), stdout);
  if (!image.empty() && !quiet) std::fprintf(stderr, "chart: wrote %s (step %d)\n", image.c_str(), step);
}

}  // namespace plbcli
