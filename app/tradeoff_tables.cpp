// psplat tradeoff's rows as text: the Markdown table, the CSV, and the JSON that --json writes
// and --resume reads back (app/tradeoff.h).
#include "app/tradeoff.h"

#include <cmath>
#include <cstdio>

#include "model/error.h"
#include "model/names.h"
#include "model/scene_checks.h"

namespace psplat::tradeoff {

std::string markdownTable(const std::vector<Row>& rows) {
  const bool popping = std::any_of(rows.begin(), rows.end(), [](const Row& r) { return r.popping.has_value(); });
  std::string out = std::string(
      "| configuration | path | prepare ms | draw ms | frame ms | bits/px | MB/frame | rmse | max abs | psnr dB | energy | ") +
      (popping ? "popping | " : "") + "Pareto |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|" +
      (popping ? "---:|" : "") + ":-:|\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "| %s | %s | %.2f | %.2f | %.2f | %d | %s | %.3g | %.3g | %.1f | %+.2e | ",
                  r.config.key().c_str(), r.hardware ? "model" : "device", r.prepareMs, r.drawMs, r.frameMs(),
                  r.bitsPerPixel, r.hardware ? std::to_string(r.bytesPerFrame / 1e6).substr(0, 6).c_str() : "",
                  r.error.rmse, r.error.maxAbs, r.error.psnrDb, r.error.energyError);
    out += line;
    if (popping) {
      std::snprintf(line, sizeof line, "%.3g | ", r.popping.value_or(0.0));
      out += r.popping ? line : "| ";
    }
    out += std::string(r.pareto ? "*" : "") + " |\n";
  }
  return out;
}

std::string csvTable(const std::vector<Row>& rows) {
  std::string out = "aa,footprint,kernel,lut,format,accum,path,prepare_ms,draw_ms,frame_ms,bits_per_pixel,bytes_per_frame,rmse,max_abs,psnr_db,energy_error,pareto,stages,fragments_blended,fragments_killed_et,popping,sh_degree\n";
  char line[512];
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "%s,%s,%s,%d,%s,%s,%s,%.6g,%.6g,%.6g,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%d\n",
                  psplat::toString(r.config.aa), psplat::toString(r.config.footprint), psplat::toString(r.config.kernel),
                  r.config.lutEntries, r.hardware ? "" : psplat::toString(r.config.format), r.config.accum.c_str(),
                  r.hardware ? "model" : "device", r.prepareMs, r.drawMs, r.frameMs(), r.bitsPerPixel, r.bytesPerFrame,
                  r.error.rmse, r.error.maxAbs, r.error.psnrDb, r.error.energyError, r.pareto ? 1 : 0);
    out += line;
    out.pop_back();  // the stages column: "sort_key_bits=12 alpha_eval=pwl:8"
    std::string stages;
    for (const auto& [name, value] : r.config.stages) stages += (stages.empty() ? "" : " ") + name + "=" + value;
    out += "," + stages + "," + std::to_string(r.fragmentsBlended) + "," + std::to_string(r.fragmentsKilledEt) + ",";
    if (r.popping) {
      std::snprintf(line, sizeof line, "%.6g", *r.popping);
      out += line;
    }
    out += "," + std::to_string(r.config.shDegree) + "\n";
  }
  return out;
}

namespace {
nlohmann::json stagesJson(const Config& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, value] : c.stages) j[name] = value;
  return j;
}
}  // namespace

nlohmann::json toJson(const Row& r) {
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"key", r.config.key()},
          {"aa", psplat::toString(r.config.aa)},
          {"footprint", psplat::toString(r.config.footprint)},
          {"kernel", psplat::toString(r.config.kernel)},
          {"lut", r.config.lutEntries},
          {"sh_degree", r.config.shDegree},
          {"format", r.hardware ? "" : psplat::toString(r.config.format)},
          {"accum", r.config.accum},
          {"path", r.hardware ? "model" : "device"},
          {"prepare_ms", r.prepareMs},
          {"draw_ms", r.drawMs},
          {"frame_ms", r.frameMs()},
          {"bits_per_pixel", r.bitsPerPixel},
          {"bytes_per_frame", r.bytesPerFrame},
          {"model_ns", r.modelNs},
          {"model_pj", r.modelPj},
          {"rmse", number(r.error.rmse)},
          {"max_abs", number(r.error.maxAbs)},
          {"psnr_db", number(r.error.psnrDb)},
          {"energy_error", number(r.error.energyError)},
          {"pareto", r.pareto},
          {"stages", stagesJson(r.config)},
          {"fragments_blended", r.fragmentsBlended},
          {"fragments_killed_et", r.fragmentsKilledEt},
          {"popping", r.popping ? number(*r.popping) : nlohmann::json(nullptr)},
          {"popping_max_lsb8", r.poppingMaxLsb8 ? number(*r.poppingMaxLsb8) : nlohmann::json(nullptr)}};
}

Row rowFromJson(const nlohmann::json& j) {
  try {
    Row r;
    r.config.aa = parseAAMode(j.at("aa").get<std::string>(), "aa");
    r.config.footprint = parseFootprintMode(j.at("footprint").get<std::string>(), "footprint");
    r.config.kernel = parseKernelType(j.at("kernel").get<std::string>(), "kernel");
    r.config.lutEntries = j.at("lut").get<int>();
    r.config.shDegree = j.value("sh_degree", 3);
    r.config.accum = j.at("accum").get<std::string>();
    r.hardware = !r.config.accum.empty();
    for (const auto& [name, value] : j.value("stages", nlohmann::json::object()).items())
      r.config.stages.emplace_back(name, value.get<std::string>());
    if (!r.hardware) r.config.format = parseTargetFormat(j.at("format").get<std::string>(), "format");
    r.prepareMs = j.at("prepare_ms").get<double>();
    r.drawMs = j.at("draw_ms").get<double>();
    r.bitsPerPixel = j.at("bits_per_pixel").get<int>();
    r.bytesPerFrame = j.at("bytes_per_frame").get<double>();
    r.modelNs = j.value("model_ns", 0.0), r.modelPj = j.value("model_pj", 0.0);
    r.fragmentsBlended = j.value("fragments_blended", std::uint64_t(0));
    r.fragmentsKilledEt = j.value("fragments_killed_et", std::uint64_t(0));
    if (j.contains("popping") && !j["popping"].is_null()) r.popping = j["popping"].get<double>();
    if (j.contains("popping_max_lsb8") && !j["popping_max_lsb8"].is_null())
      r.poppingMaxLsb8 = j["popping_max_lsb8"].get<double>();
    auto number = [&](const char* key) { return j.at(key).is_null() ? INFINITY : j.at(key).get<double>(); };
    r.error.rmse = number("rmse");
    r.error.maxAbs = number("max_abs");
    r.error.psnrDb = number("psnr_db");
    r.error.energyError = number("energy_error");
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("a row of the trade-off JSON is malformed (") + e.what() + ")");
  }
}

}  // namespace psplat::tradeoff
