#include "quality/quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "util/worker_pool.hpp"

extern "C" {
#include "common/hex_metrics.h"
#include "common/hex_quality.h"
}

namespace hexsmooth {

std::vector<double> hex_scaled_jacobians(const HexMesh& mesh) {
  std::vector<double> js(mesh.num_hexes());
  WorkerPool pool(WorkerPool::default_workers());
  pool.run(js.size(), [&](int, size_t begin, size_t end) {
    double c[24];
    for (size_t h = begin; h < end; ++h) {
      mesh.hex_coords(int32_t(h), c);
      js[h] = hs_hex_scaled_jacobian(c);
    }
  });
  return js;
}

namespace {
constexpr double kMeanScale = 4294967296.0;  // 2^32: Js in fixed point, summed exactly as integers

int histogram_bin(double js) {
  if (js <= 0.0) return 0;
  return std::min(kHistogramBins - 1, std::max(1, static_cast<int>(std::ceil(js * 10.0))));
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
}  // namespace

std::string histogram_label(int bin) {
  if (bin == 0) return "<= 0";
  return fixed((bin - 1) / 10.0, 1) + " - " + fixed(bin / 10.0, 1);
}

QualitySummary summarize(const HexMesh& mesh, const std::vector<double>& js, double threshold,
                         int worst_count) {
  return summarize(mesh.hex_gid, mesh.num_nodes(), js, threshold, worst_count);
}

namespace {
bool worse(const std::pair<int64_t, double>& a, const std::pair<int64_t, double>& b) {
  return a.second != b.second ? a.second < b.second : a.first < b.first;
}
}  // namespace

QualitySummary combine(const std::vector<QualitySummary>& parts, int worst_count) {
  QualitySummary q = parts.at(0);
  std::vector<std::pair<int64_t, double>> worst = q.worst;
  for (size_t p = 1; p < parts.size(); ++p) {
    const QualitySummary& r = parts[p];
    if (r.hexes > 0) q.min_js = q.hexes > 0 ? std::min(q.min_js, r.min_js) : r.min_js;
    q.hexes += r.hexes, q.nodes += r.nodes;
    q.inverted += r.inverted, q.below_threshold += r.below_threshold, q.js_sum += r.js_sum;
    for (int b = 0; b < kHistogramBins; ++b) q.histogram[b] += r.histogram[b];
    worst.insert(worst.end(), r.worst.begin(), r.worst.end());
  }
  std::sort(worst.begin(), worst.end(), worse);
  worst.resize(std::min(worst.size(), static_cast<size_t>(std::max(0, worst_count))));
  q.worst = worst;
  q.mean_js = q.hexes ? static_cast<double>(q.js_sum) / kMeanScale / double(q.hexes) : 0.0;
  return q;
}

QualitySummary summarize(const std::vector<int64_t>& hex_gid, int64_t nodes,
                         const std::vector<double>& js, double threshold, int worst_count) {
  QualitySummary q;
  q.hexes = static_cast<int64_t>(js.size());
  q.nodes = nodes;
  q.threshold = threshold;
  q.histogram.assign(kHistogramBins, 0);
  q.min_js = js.empty() ? 0.0 : 1.0;
  int64_t sum = 0;
  for (double v : js) {
    q.min_js = std::min(q.min_js, v);
    q.inverted += v <= 0.0;
    q.below_threshold += v < threshold;
    ++q.histogram[histogram_bin(v)];
    sum += std::llround(v * kMeanScale);
  }
  q.js_sum = sum;
  q.mean_js = js.empty() ? 0.0 : static_cast<double>(sum) / kMeanScale / double(js.size());
  std::vector<std::pair<int64_t, double>> all;
  all.reserve(js.size());
  for (size_t h = 0; h < js.size(); ++h) all.emplace_back(hex_gid[h], js[h]);
  const size_t keep = std::min(all.size(), static_cast<size_t>(std::max(0, worst_count)));
  std::partial_sort(all.begin(), all.begin() + keep, all.end(), worse);
  q.worst.assign(all.begin(), all.begin() + keep);
  return q;
}

std::vector<BlockSummary> block_summaries(const HexMesh& mesh, const std::vector<double>& js) {
  const std::vector<ElementBlock> blocks = element_blocks(mesh);
  if (blocks.size() < 2) return {};
  std::vector<BlockSummary> out(blocks.size());
  for (size_t b = 0; b < blocks.size(); ++b)
    out[b].id = blocks[b].id, out[b].name = blocks[b].name, out[b].min_js = 1;
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    BlockSummary& b = out[size_t(block_of(mesh, h))];
    double c[24];
    mesh.hex_coords(h, c);
    ++b.hexes;
    b.min_js = std::min(b.min_js, js[size_t(h)]);
    b.volume += hs_hex_volume(c);
  }
  return out;
}

std::string format_blocks(const std::vector<BlockSummary>& blocks) {
  std::string s = blocks.empty() ? "" : "block  name                 hexes    min Js      volume\n";
  char line[160];
  for (const BlockSummary& b : blocks) {
    std::snprintf(line, sizeof line, "%5lld  %-18s %8lld  %8.4f  %10.6g\n", (long long)b.id,
                  b.name.c_str(), (long long)b.hexes, b.min_js, b.volume);
    s += line;
  }
  return s;
}

std::string blocks_json(const std::vector<BlockSummary>& blocks) {
  nlohmann::json out = nlohmann::json::array();
  for (const BlockSummary& b : blocks)
    out.push_back({{"id", b.id},
                   {"name", b.name},
                   {"hexes", b.hexes},
                   {"min_js", b.min_js},
                   {"volume", b.volume}});
  return out.dump();
}

std::string format_quality_table(const QualitySummary& q) {
  std::string s;
  char line[160];
  std::snprintf(line, sizeof line,
                "hexes %lld, nodes %lld\nscaled Jacobian  min %.4f  mean %.4f\n"
                "inverted (Js <= 0): %lld   below %.2f: %lld\n",
                (long long)q.hexes, (long long)q.nodes, q.min_js, q.mean_js, (long long)q.inverted,
                q.threshold, (long long)q.below_threshold);
  s += line;
  const int64_t peak =
      std::max<int64_t>(1, *std::max_element(q.histogram.begin(), q.histogram.end()));
  for (int b = 0; b < kHistogramBins; ++b) {
    const int bar = static_cast<int>(40 * q.histogram[b] / peak);
    std::snprintf(line, sizeof line, "  %-10s %8lld  %s\n", histogram_label(b).c_str(),
                  (long long)q.histogram[b], std::string(bar, '#').c_str());
    s += line;
  }
  s += "worst hexes (global id: Js):";
  for (const auto& [gid, v] : q.worst) {
    std::snprintf(line, sizeof line, " %lld: %.4f", (long long)gid, v);
    s += line;
  }
  return s + "\n";
}

std::string format_before_after(const QualitySummary& b, const QualitySummary& a) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "                      before      after\n"
                "min scaled Jacobian %9.4f  %9.4f\n"
                "mean scaled Jacobian%9.4f  %9.4f\n"
                "inverted (<= 0)     %9lld  %9lld\n"
                "below %-14.2f%9lld  %9lld\n",
                b.min_js, a.min_js, b.mean_js, a.mean_js, (long long)b.inverted,
                (long long)a.inverted, a.threshold, (long long)b.below_threshold,
                (long long)a.below_threshold);
  return buf;
}

std::string quality_json(const QualitySummary& q) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "{\"hexes\": %lld, \"nodes\": %lld, \"min_js\": %.17g, \"mean_js\": %.17g, "
                "\"inverted\": %lld, \"threshold\": %.17g, \"below_threshold\": %lld, ",
                (long long)q.hexes, (long long)q.nodes, q.min_js, q.mean_js, (long long)q.inverted,
                q.threshold, (long long)q.below_threshold);
  std::string s = buf;
  s += "\"histogram\": [";
  for (int b = 0; b < kHistogramBins; ++b)
    s += (b ? ", " : "") + std::string("{\"bin\": \"") + histogram_label(b) +
         "\", \"count\": " + std::to_string(q.histogram[b]) + "}";
  s += "], \"worst\": [";
  for (size_t i = 0; i < q.worst.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%s{\"id\": %lld, \"js\": %.17g}", i ? ", " : "",
                  (long long)q.worst[i].first, q.worst[i].second);
    s += buf;
  }
  return s + "]}";
}

namespace {
std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}
}  // namespace

std::string histogram_svg(const std::string& title, const QualitySummary& first,
                          const QualitySummary* second) {
  const int width = 640, height = 360, left = 60, bottom = 300, plot_h = 240;
  const int slot = (width - left - 20) / kHistogramBins;
  int64_t peak = 1;
  for (int64_t c : first.histogram) peak = std::max(peak, c);
  if (second)
    for (int64_t c : second->histogram) peak = std::max(peak, c);
  std::string s;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
                "font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%%\" "
                "height=\"100%%\" fill=\"white\"/>\n",
                width, height);
  s += buf;
  s += "<text x=\"" + std::to_string(left) + "\" y=\"24\" font-size=\"14\">" + xml_escape(title) +
       " (hexes per scaled Jacobian bin)</text>\n";
  const QualitySummary* sets[2] = {&first, second};
  const char* colours[2] = {"#d62728", "#1f77b4"};
  const char* names[2] = {second ? "before" : "hexes", "after"};
  for (int k = 0; k < (second ? 2 : 1); ++k) {
    const int bar_w = second ? slot / 2 - 2 : slot - 4;
    for (int b = 0; b < kHistogramBins; ++b) {
      const int h = static_cast<int>(plot_h * sets[k]->histogram[b] / peak);
      const int x = left + b * slot + 2 + k * (bar_w + 1);
      std::snprintf(buf, sizeof buf,
                    "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"%s\"/>\n", x,
                    bottom - h, bar_w, h, colours[k]);
      s += buf;
    }
    const int legend_y = 36 + 16 * k;
    std::snprintf(buf, sizeof buf,
                  "<rect x=\"%d\" y=\"%d\" width=\"10\" height=\"10\" fill=\"%s\"/><text "
                  "x=\"%d\" y=\"%d\">%s: min %.3f, %lld inverted</text>\n",
                  width - 250, legend_y, colours[k], width - 235, legend_y + 9, names[k],
                  sets[k]->min_js, (long long)sets[k]->inverted);
    s += buf;
  }
  for (int b = 0; b < kHistogramBins; ++b) {
    std::snprintf(buf, sizeof buf,
                  "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\" font-size=\"9\">%s</text>\n",
                  left + b * slot + slot / 2, bottom + 16, xml_escape(histogram_label(b)).c_str());
    s += buf;
  }
  std::snprintf(buf, sizeof buf,
                "<line x1=\"%d\" y1=\"%d\" x2=\"%d\" y2=\"%d\" stroke=\"black\"/>\n"
                "<text x=\"%d\" y=\"%d\" text-anchor=\"end\">%lld</text>\n"
                "<text x=\"%d\" y=\"%d\" text-anchor=\"end\">0</text>\n",
                left, bottom, width - 20, bottom, left - 6, bottom - plot_h + 4, (long long)peak,
                left - 6, bottom + 4);
  s += buf;
  return s + "</svg>\n";
}

}  // namespace hexsmooth
