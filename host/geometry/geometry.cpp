#include "geometry/geometry.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>

#include "geometry/image_geometry.hpp"
#include "geometry/stl_geometry.hpp"
#include "util/errors.hpp"
#include "util/input_file.hpp"

namespace hexsmooth {

double Geometry::phi(const double p[3], double grad[3], int* surface) const {
  if (host_phi) return host_phi->phi(p, grad, surface);
  const hs_geometry g = buffers.view();
  return hs_geometry_phi(&g, p, grad, surface);
}

namespace {

// phi(p) at every point of the grid, x fastest.
template <typename Phi>
std::vector<double> point_by_point(const GridAxes& axes, Phi&& phi) {
  std::vector<double> out;
  out.reserve(axes[0].size() * axes[1].size() * axes[2].size());
  for (double z : axes[2])
    for (double y : axes[1])
      for (double x : axes[0]) {
        const double p[3] = {x, y, z};
        out.push_back(phi(p));
      }
  return out;
}

}  // namespace

std::vector<double> HostPhi::phi_on_grid(const GridAxes& axes, double) const {
  return point_by_point(axes, [this](const double* p) {
    double grad[3];
    int surface;
    return phi(p, grad, &surface);
  });
}

std::vector<double> Geometry::phi_on_grid(const GridAxes& axes, double band) const {
  if (host_phi) return host_phi->phi_on_grid(axes, band);
  const hs_geometry g = buffers.view();
  return point_by_point(axes, [&g](const double* p) {
    int surface;
    return hs_geometry_value(&g, p, &surface);
  });
}

double Geometry::surface_distance(int surface, const double p[3], double grad[3]) const {
  const hs_geometry g = buffers.view();
  return hs_geometry_surface_distance(&g, surface, p, grad);
}

bool Geometry::project_boundary(const hs_projection_rule& rule, double p[3]) const {
  const hs_geometry g = buffers.view();
  return hs_geometry_project_boundary(&g, rule, p) != 0;
}

bool Geometry::project(const int* ids, int m, const hs_projection_rule& rule, double p[3]) const {
  const hs_geometry g = buffers.view();
  return hs_geometry_project(&g, ids, m, rule, p) != 0;
}

namespace {

using nlohmann::json;

// What a spec may ask for. Each limit keeps a small file from crashing the parser, overrunning the
// evaluator or asking for arithmetic that overflows; none is near what a real part needs.
//
// JSON nesting: a right-nested chain of 31 unions (the deepest tree the evaluator's stack allows)
// nests 66 levels; recursion over 100 levels stays far from the C stack's limit.
constexpr int kMaxJsonDepth = 100;
constexpr int kMaxPrimitives = 1000;         // each point evaluates every one of them
constexpr size_t kMaxSpecBytes = 16u << 20;  // a spec is a few KB
constexpr double kMaxCoordinate = 1e12;      // |coordinate|, length or scale, in the file and
                                             // in the world: squares and cubes stay finite
constexpr double kMinLength = 1e-12;         // a radius, size, scale or axis component
constexpr double kMinRelativeSize = 1e-9;    // the part's size against its distance from the
                                             // origin: below it grid points would collapse
constexpr size_t kEchoChars = 60;            // of a string or key echoed in a message

// Text from the input made fit for a one-line message: printable ASCII ('?' for anything else),
// at most `max` characters.
std::string printable(const std::string& s, size_t max) {
  std::string out;
  for (size_t i = 0; i < s.size() && out.size() < max; ++i)
    out += s[i] >= 0x20 && s[i] < 0x7f ? s[i] : '?';
  if (s.size() > max) out += "...";
  return out;
}

std::string key_text(const std::string& key) { return "'" + printable(key, kEchoChars) + "'"; }

// A JSON path for a message: a deep one keeps its start and its end.
std::string path_text(const std::string& path) {
  if (path.size() <= 160) return printable(path, 160);
  return printable(path.substr(0, 60), 60) + "..." + printable(path.substr(path.size() - 90), 90);
}

// What a value is, for "expected X, found Y": short and one line, never a dump of a large value.
std::string describe(const json& j) {
  if (j.is_object()) return "an object";
  if (j.is_array()) return "a list of " + std::to_string(j.size());
  if (j.is_string())
    return "the string \"" + printable(j.get_ref<const std::string&>(), kEchoChars) + "\"";
  return j.dump();  // null, true, false or a number
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Watches the parser's events for what the finished document can no longer show: a duplicate key
// (nlohmann keeps the last one silently) and nesting deeper than kMaxJsonDepth (refused while it
// is read, so neither our recursive descent nor json::dump ever sees it). Knows the JSON path of
// the value being read, for those errors and for a number out of double's range.
class JsonWatch {
 public:
  explicit JsonWatch(std::string origin) : origin_(std::move(origin)) {}

  bool operator()(json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    if (event == E::object_start || event == E::array_start || event == E::value) begin_value();
    if (event == E::object_start || event == E::array_start) {
      if (int(levels_.size()) >= kMaxJsonDepth)
        fail(path(), "nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
      levels_.push_back({event == E::object_start, "", 0, {}});
    } else if (event == E::object_end || event == E::array_end) {
      levels_.pop_back();
    } else if (event == E::key) {
      Level& l = levels_.back();
      l.key = parsed.get<std::string>();
      if (!l.keys.insert(l.key).second)
        fail(container_path(), "duplicate key " + key_text(l.key) + " (give each key once)");
    }
    return true;
  }

  // The path of the value being read (or about to be): the pending key or list index.
  std::string path() const {
    std::string p;
    for (const Level& l : levels_)
      p += "/" + (l.object ? l.key : std::to_string(l.items > 0 ? l.items - 1 : 0));
    return p;
  }
  std::string pending_path() const {
    if (levels_.empty() || levels_.back().object) return path();
    return container_path() + "/" + std::to_string(levels_.back().items);
  }

  [[noreturn]] void fail(const std::string& where, const std::string& msg) const {
    throw InputError(origin_ + ": " + (where.empty() ? "" : path_text(where) + ": ") + msg);
  }

 private:
  struct Level {
    bool object;
    std::string key;  // objects: the key being read
    int64_t items;    // lists: elements begun
    std::set<std::string> keys;
  };

  void begin_value() {
    if (!levels_.empty() && !levels_.back().object) ++levels_.back().items;
  }
  std::string container_path() const {
    std::string p;
    for (size_t i = 0; i + 1 < levels_.size(); ++i)
      p += "/" + (levels_[i].object ? levels_[i].key : std::to_string(levels_[i].items - 1));
    return p;
  }

  std::string origin_;
  std::vector<Level> levels_;
};

// p_world = s * R * q + t
struct Similarity {
  double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double t[3] = {0, 0, 0};
  double s = 1;

  Similarity then(const Similarity& inner) const {  // this applied after inner
    Similarity o;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) {
        double v = 0;
        for (int k = 0; k < 3; ++k) v += R[3 * r + k] * inner.R[3 * k + c];
        o.R[3 * r + c] = v;
      }
    for (int r = 0; r < 3; ++r) {
      double v = 0;
      for (int k = 0; k < 3; ++k) v += R[3 * r + k] * inner.t[k];
      o.t[r] = s * v + t[r];
    }
    o.s = s * inner.s;
    return o;
  }
  void apply(const double q[3], double p[3]) const {
    for (int r = 0; r < 3; ++r)
      p[r] = s * (R[3 * r] * q[0] + R[3 * r + 1] * q[1] + R[3 * r + 2] * q[2]) + t[r];
  }
};

Similarity rotation(const double axis_in[3], double radians) {  // Rodrigues
  const double n =
      std::sqrt(axis_in[0] * axis_in[0] + axis_in[1] * axis_in[1] + axis_in[2] * axis_in[2]);
  const double x = axis_in[0] / n, y = axis_in[1] / n, z = axis_in[2] / n;
  const double c = std::cos(radians), s = std::sin(radians), C = 1 - c;
  Similarity o;
  const double R[9] = {c + x * x * C,     x * y * C - z * s, x * z * C + y * s,
                       y * x * C + z * s, c + y * y * C,     y * z * C - x * s,
                       z * x * C - y * s, z * y * C + x * s, c + z * z * C};
  std::copy(R, R + 9, o.R);
  return o;
}

// The rotation taking local +z to `axis`.
Similarity z_to(const double axis[3]) {
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double a[3] = {axis[0] / n, axis[1] / n, axis[2] / n};
  const double cross[3] = {-a[1], a[0], 0.0};  // z x a
  const double sin_t = std::sqrt(cross[0] * cross[0] + cross[1] * cross[1]);
  if (sin_t < 1e-15) {  // a is a unit vector: this is an angle, no length to scale by
    if (a[2] > 0) return Similarity{};
    const double x_axis[3] = {1, 0, 0};
    return rotation(x_axis, M_PI);
  }
  return rotation(cross, std::atan2(sin_t, a[2]));
}

class Parser {
 public:
  Parser(std::string origin, Geometry& g) : origin_(std::move(origin)), g_(g) {}

  [[noreturn]] void fail(const std::string& where, const std::string& msg) const {
    throw InputError(origin_ + ": " + (where.empty() ? "" : path_text(where) + ": ") + msg);
  }

  // A coordinate, length, scale or angle: finite and within kMaxCoordinate.
  double number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "expected a number, found " + describe(j));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(where, "not a finite number");
    if (std::fabs(v) > kMaxCoordinate)
      fail(where, "out of range: " + short_number(v) + " (at most " + short_number(kMaxCoordinate) +
                      " in magnitude)");
    return v;
  }
  double positive(const json& j, const std::string& where) const {
    const double v = number(j, where);
    if (!(v > 0)) fail(where, "must be positive, found " + describe(j));
    if (v < kMinLength)
      fail(where, "too small: " + short_number(v) + " (at least " + short_number(kMinLength) + ")");
    return v;
  }
  std::string string_value(const json& j, const std::string& where) const {
    if (!j.is_string()) fail(where, "expected a string, found " + describe(j));
    return j.get<std::string>();
  }
  void vec3(const json& j, const std::string& where, double out[3]) const {
    if (!j.is_array() || j.size() != 3) fail(where, "expected [x, y, z], found " + describe(j));
    for (int a = 0; a < 3; ++a) out[a] = number(j[a], where + "/" + std::to_string(a));
  }
  // An axis or normal: its largest component must be long enough that the squares summed to
  // normalize it cannot underflow to zero (which would give NaN).
  void direction(const json& j, const std::string& where, double out[3]) const {
    vec3(j, where, out);
    if (out[0] == 0 && out[1] == 0 && out[2] == 0) fail(where, "the vector must not be zero");
    const double longest = std::max({std::fabs(out[0]), std::fabs(out[1]), std::fabs(out[2])});
    if (longest < kMinLength)
      fail(where, "too short to give a direction (largest component " + short_number(longest) +
                      ", at least " + short_number(kMinLength) + ")");
  }

  // Emits the postfix program of a node; returns its world bounding box. The recursion is as deep
  // as the JSON, which JsonWatch has bounded by kMaxJsonDepth before this runs.
  void node(const json& j, const std::string& where, const Similarity& parent, double lo[3],
            double hi[3]) {
    if (!j.is_object()) fail(where, "expected an object, found " + describe(j));
    Similarity scale, rotate, translate;
    static const char* kShapes[] = {"sphere",    "box",   "cylinder",     "cone",      "torus",
                                    "halfspace", "union", "intersection", "difference"};
    std::string shape;
    for (const auto& [key, value] : j.items()) {
      bool known_shape = false;
      for (const char* s : kShapes) known_shape |= key == s;
      if (known_shape) {
        if (!shape.empty())
          fail(where, "both " + key_text(shape) + " and " + key_text(key) + " in one node");
        shape = key;
      } else if (key == "translate") {
        vec3(value, where + "/translate", translate.t);
      } else if (key == "rotate") {
        if (!value.is_object() || !value.contains("axis") || !value.contains("degrees") ||
            value.size() != 2)
          fail(where + "/rotate", "expected {\"axis\": [x, y, z], \"degrees\": d}");
        double axis[3];
        direction(value["axis"], where + "/rotate/axis", axis);
        rotate = rotation(axis, number(value["degrees"], where + "/rotate/degrees") * M_PI / 180);
      } else if (key == "scale") {
        scale.s = positive(value, where + "/scale");
      } else if (key == "name") {
        string_value(value, where + "/name");
      } else if (key != "surfaces") {
        fail(where, "unknown key " + key_text(key));
      }
    }
    if (shape.empty())
      fail(where,
           "no shape (one of sphere, box, cylinder, cone, torus, halfspace, union, intersection, "
           "difference)");
    // A node's transforms apply to its shape: scale first, then rotate, then translate.
    const Similarity frame = parent.then(translate.then(rotate.then(scale)));
    const json& body = j[shape];
    if (shape == "union" || shape == "intersection" || shape == "difference") {
      if (!body.is_array() || body.size() < 2)
        fail(where + "/" + shape, "expected a list of at least two shapes");
      if (j.contains("surfaces"))
        fail(where, "'surfaces' names a primitive's surfaces; this is a " + shape);
      const int op = shape == "union"          ? HS_GEOM_UNION
                     : shape == "intersection" ? HS_GEOM_INTERSECTION
                                               : HS_GEOM_DIFFERENCE;
      for (size_t i = 0; i < body.size(); ++i) {
        double clo[3], chi[3];
        node(body[i], where + "/" + shape + "/" + std::to_string(i), frame, clo, chi);
        if (i == 0) {
          std::copy(clo, clo + 3, lo), std::copy(chi, chi + 3, hi);
          continue;
        }
        // a - b - c = (a - b) - c; union and intersection fold left too
        emit_op(op);
        for (int a = 0; a < 3; ++a) {
          if (op == HS_GEOM_UNION) lo[a] = std::min(lo[a], clo[a]), hi[a] = std::max(hi[a], chi[a]);
          if (op == HS_GEOM_INTERSECTION)
            lo[a] = std::max(lo[a], clo[a]), hi[a] = std::min(hi[a], chi[a]);
        }
      }
      return;
    }
    primitive(shape, body, where + "/" + shape, j, frame, lo, hi);
  }

  int primitives = 0;
  double single_volume = -1;

 private:
  // The evaluator keeps one value per primitive until an operation folds two into one, in a
  // fixed array of HS_GEOM_MAX_STACK (kernels/common/csg_geometry.h, which does not check): a
  // program needing more would write past it. Tracked as the program is emitted, in evaluation
  // order.
  void push_value(const std::string& where) {
    if (++stack_ > HS_GEOM_MAX_STACK)
      fail(where, "the CSG tree needs more than " + std::to_string(HS_GEOM_MAX_STACK) +
                      " values on the evaluator's stack: nest lists less deeply in later items "
                      "(union [a, union [b, c]] is union [a, b, c])");
  }

  void emit_op(int op) {
    std::vector<double> ins(HS_GEOM_STRIDE, 0.0);
    ins[0] = op;
    g_.buffers.reals.insert(g_.buffers.reals.end(), ins.begin(), ins.end());
    ++g_.buffers.count;
    --stack_;  // two values in, one out
  }

  // A primitive's world frame and box must stay in range whatever its transforms multiply to.
  void check_world(const Similarity& world, const double lo[3], const double hi[3],
                   const std::string& where) const {
    if (!(world.s >= kMinLength && world.s <= kMaxCoordinate))
      fail(where, "the transforms scale it by " + short_number(world.s) + " (from " +
                      short_number(kMinLength) + " to " + short_number(kMaxCoordinate) + ")");
    for (int a = 0; a < 3; ++a) {
      const double reach =
          std::max({std::fabs(world.t[a]), std::isinf(lo[a]) ? 0 : std::fabs(lo[a]),
                    std::isinf(hi[a]) ? 0 : std::fabs(hi[a])});
      if (!(reach <= kMaxCoordinate))
        fail(where, "reaches " + short_number(reach) + " after its transforms (at most " +
                        short_number(kMaxCoordinate) + " from the origin)");
    }
  }

  void primitive(const std::string& kind, const json& body, const std::string& where, const json& j,
                 const Similarity& frame, double lo[3], double hi[3]) {
    if (!body.is_object()) fail(where, "expected an object of parameters, found " + describe(body));
    if (++primitives > kMaxPrimitives)
      fail(where, "more than " + std::to_string(kMaxPrimitives) + " primitives");
    auto need = [&](const char* key) -> const json& {
      if (!body.contains(key)) fail(where, std::string("missing '") + key + "'");
      return body[key];
    };
    auto check_keys = [&](std::initializer_list<const char*> allowed) {
      for (const auto& [key, v] : body.items()) {
        bool ok = false;
        for (const char* a : allowed) ok |= key == a;
        if (!ok) fail(where, "unknown key " + key_text(key) + " for " + kind);
      }
    };
    Similarity place;  // primitive's own centre and axis
    double par[6] = {0, 0, 0, 0, 0, 0};
    double ext[3];  // local half extents for the bounding box
    int prim = 0;
    double volume = -1;
    double axis[3] = {0, 0, 1};
    if (kind == "halfspace") {
      check_keys({"point", "normal"});
      vec3(need("point"), where + "/point", place.t);
      direction(need("normal"), where + "/normal", axis);
      prim = HS_PRIM_HALFSPACE;
      ext[0] = ext[1] = ext[2] = INFINITY;
    } else {
      if (body.contains("center")) vec3(body["center"], where + "/center", place.t);
      if (body.contains("axis")) direction(body["axis"], where + "/axis", axis);
      if (kind == "sphere") {
        check_keys({"center", "radius"});
        prim = HS_PRIM_SPHERE;
        par[0] = positive(need("radius"), where + "/radius");
        ext[0] = ext[1] = ext[2] = par[0];
        volume = 4.0 / 3.0 * M_PI * std::pow(par[0], 3);
      } else if (kind == "box") {
        check_keys({"center", "size"});
        prim = HS_PRIM_BOX;
        const json& size = need("size");
        vec3(size, where + "/size", ext);
        for (int a = 0; a < 3; ++a) {
          positive(size[a], where + "/size/" + std::to_string(a));
          par[a] = ext[a] / 2, ext[a] /= 2;
        }
        volume = 8 * par[0] * par[1] * par[2];
      } else if (kind == "cylinder" || kind == "cone") {
        check_keys({"center", "radius", "height", "axis"});
        prim = kind == "cylinder" ? HS_PRIM_CYLINDER : HS_PRIM_CONE;
        par[0] = positive(need("radius"), where + "/radius");
        par[1] = positive(need("height"), where + "/height") / 2;
        ext[0] = ext[1] = par[0], ext[2] = par[1];
        volume = M_PI * par[0] * par[0] * 2 * par[1] / (prim == HS_PRIM_CONE ? 3 : 1);
      } else if (kind == "torus") {
        check_keys({"center", "major_radius", "minor_radius", "axis"});
        prim = HS_PRIM_TORUS;
        par[0] = positive(need("major_radius"), where + "/major_radius");
        par[1] = positive(need("minor_radius"), where + "/minor_radius");
        if (par[1] >= par[0]) fail(where, "minor_radius must be smaller than major_radius");
        ext[0] = ext[1] = par[0] + par[1], ext[2] = par[1];
        volume = 2 * M_PI * M_PI * par[0] * par[1] * par[1];
      }
    }
    const Similarity axis_rot = z_to(axis);
    for (int k = 0; k < 9; ++k) place.R[k] = axis_rot.R[k];
    const Similarity world = frame.then(place);

    // Bounding box: the 8 transformed corners of the local box.
    for (int a = 0; a < 3; ++a) lo[a] = INFINITY, hi[a] = -INFINITY;
    if (std::isinf(ext[0])) {
      for (int a = 0; a < 3; ++a) lo[a] = -INFINITY, hi[a] = INFINITY;
    } else {
      for (int c = 0; c < 8; ++c) {
        const double q[3] = {c & 1 ? ext[0] : -ext[0], c & 2 ? ext[1] : -ext[1],
                             c & 4 ? ext[2] : -ext[2]};
        double p[3];
        world.apply(q, p);
        for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
      }
    }
    check_world(world, lo, hi, where);
    push_value(where);

    std::vector<double> ins(HS_GEOM_STRIDE, 0.0);
    ins[0] = HS_GEOM_PRIMITIVE;
    ins[1] = prim;
    ins[2] = g_.surfaces();
    for (int r = 0; r < 3; ++r)  // world-to-local rotation = R^T
      for (int c = 0; c < 3; ++c) ins[3 + 3 * r + c] = world.R[3 * c + r];
    for (int a = 0; a < 3; ++a) ins[12 + a] = world.t[a];
    ins[15] = world.s;
    for (int k = 0; k < 6; ++k) ins[16 + k] = par[k];
    g_.buffers.reals.insert(g_.buffers.reals.end(), ins.begin(), ins.end());
    ++g_.buffers.count;
    single_volume = volume < 0 ? -1 : volume * world.s * world.s * world.s;

    // Surface names: the node's "surfaces" list, else "<name>.<face>".
    static const char* kFaces[6][6] = {{""},
                                       {"-x", "+x", "-y", "+y", "-z", "+z"},
                                       {"side", "bottom", "top"},
                                       {"side", "base"},
                                       {""},
                                       {""}};
    const int n = hs_prim_surface_count(prim);
    const std::string base =
        j.contains("name") ? j["name"].get<std::string>() : kind + std::to_string(primitives);
    if (j.contains("surfaces")) {
      const json& names = j["surfaces"];
      if (!names.is_array() || names.size() != size_t(n))
        fail(where, kind + " has " + std::to_string(n) +
                        " surface(s): 'surfaces' must list that many names");
      for (const auto& s : names) {
        if (!s.is_string()) fail(where, "surface names must be strings");
        g_.surface_names.push_back(s.get<std::string>());
      }
    } else {
      for (int f = 0; f < n; ++f)
        g_.surface_names.push_back(n == 1 ? base : base + "." + kFaces[prim][f]);
    }
  }

  std::string origin_;
  Geometry& g_;
  int stack_ = 0;  // values on the evaluator's stack after the instructions emitted so far
};

std::pair<int, int> line_column(const std::string& text, size_t byte) {
  int line = 1, col = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, col = 1;
    else
      ++col;
  }
  return {line, col};
}

// Where the message of a parse error starts ("[json.exception...] parse error at line 2, column
// 39: syntax error ..." -> "syntax error ..."): we give the line and column ourselves.
std::string parse_error_text(const std::string& what) {
  size_t from = what.find("column ");
  from = what.find(": ", from == std::string::npos ? 0 : from);
  return printable(from == std::string::npos ? what : what.substr(from + 2), 160);
}

// The document, read under JsonWatch. Malformed JSON gets line and column; a number beyond
// double's range (nlohmann refuses 1e999 with out_of_range) the JSON path.
json read_json(const std::string& text, const std::string& origin) {
  JsonWatch watch(origin);
  try {
    return json::parse(text, [&watch](int, json::parse_event_t e, json& v) { return watch(e, v); });
  } catch (const json::parse_error& e) {
    const auto [line, col] = line_column(text, e.byte > 0 ? e.byte - 1 : 0);
    throw InputError(origin + ":" + std::to_string(line) + ":" + std::to_string(col) +
                     ": malformed JSON (" + parse_error_text(e.what()) + ")");
  } catch (const json::out_of_range& e) {
    const std::string what = e.what();
    const size_t from = what.find("] ");
    watch.fail(watch.pending_path(),
               "number out of range (" +
                   printable(from == std::string::npos ? what : what.substr(from + 2), 80) + ")");
  }
}

// The analytic volume given in the file (only checked against, never trusted for sizing).
double claimed_volume(const Parser& p, const json& j) {
  if (!j.is_number()) p.fail("/volume", "expected a number, found " + describe(j));
  const double v = j.get<double>();
  if (!(v > 0)) p.fail("/volume", "must be positive, found " + describe(j));
  const double most = kMaxCoordinate * kMaxCoordinate * kMaxCoordinate;
  if (!(v <= most)) p.fail("/volume", "out of range: " + short_number(v));
  return v;
}

// The world box must be bounded, not empty, and large enough against its distance from the
// origin that the grid's points, h apart, stay distinct doubles.
void check_box(const Parser& p, const double lo[3], const double hi[3]) {
  double longest = 0, farthest = 0;
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(lo[a]) || !std::isfinite(hi[a]))
      p.fail("/geometry", "the volume is unbounded (intersect half-spaces with a bounded shape)");
    if (!(hi[a] > lo[a]))
      p.fail("/geometry", "the volume is empty (its bounding box has no extent)");
    longest = std::max(longest, hi[a] - lo[a]);
    farthest = std::max({farthest, std::fabs(lo[a]), std::fabs(hi[a])});
  }
  char buf[160];
  if (longest < kMinLength) {
    std::snprintf(buf, sizeof buf, "the geometry is too small (%.0e across, at least %.0e)",
                  longest, kMinLength);
    p.fail("/geometry", buf);
  }
  if (longest < kMinRelativeSize * farthest) {
    std::snprintf(buf, sizeof buf,
                  "the geometry (%.0e across) is too small for its distance from the origin "
                  "(%.0e): move it nearer",
                  longest, farthest);
    p.fail("/geometry", buf);
  }
}

}  // namespace

Geometry parse_geometry(const std::string& text, const std::string& origin) {
  const json doc = read_json(text, origin);
  Geometry g;
  g.origin = origin;
  Parser p(origin, g);
  if (!doc.is_object())
    p.fail("", "expected an object with a \"geometry\", found " + describe(doc));
  for (const auto& [key, v] : doc.items())
    if (key != "name" && key != "geometry" && key != "volume" && key != "description")
      p.fail("",
             "unknown key " + key_text(key) + " (expected name, description, geometry, volume)");
  if (!doc.contains("geometry")) p.fail("", "no \"geometry\"");
  g.name = doc.contains("name") ? p.string_value(doc["name"], "/name") : "geometry";
  if (doc.contains("description")) p.string_value(doc["description"], "/description");
  double lo[3], hi[3];
  try {
    p.node(doc["geometry"], "/geometry", Similarity{}, lo, hi);
  } catch (const json::exception& e) {  // not expected: every value's type is checked first
    throw InputError(origin + ": " + printable(e.what(), 160));
  }
  check_box(p, lo, hi);
  for (int a = 0; a < 3; ++a) g.lo[a] = lo[a], g.hi[a] = hi[a];
  if (doc.contains("volume"))
    g.volume = claimed_volume(p, doc["volume"]);
  else if (p.primitives == 1)
    g.volume = p.single_volume;
  return g;
}

bool is_image_path(const std::string& path) {
  const std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  return ext == ".npy" || ext == ".NPY";
}

Geometry load_geometry(const std::string& path, const GeometryOptions& options) {
  const std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  if (ext == ".stl" || ext == ".STL") {
    TriangleSurfaceOptions surface;
    surface.feature_angle = options.feature_angle;
    return stl_geometry(read_stl(path), surface);
  }
  if (is_image_path(path)) return image_geometry(read_npy_labels(path), options.image);
  return parse_geometry(read_input_file(path, kMaxSpecBytes), path);
}

const char* default_geometry_json() {
  return R"({
  "name": "block with a rimmed hole",
  "description": "built-in default: a block with a cylindrical hole and a torus rim around it",
  "volume": 12.0140397931,
  "geometry": {
    "difference": [
      {"union": [
        {"box": {"center": [0, 0, 0], "size": [4, 3, 1]}, "name": "block"},
        {"torus": {"center": [0, 0, 0.5], "major_radius": 0.9, "minor_radius": 0.3}, "name": "rim"}
      ]},
      {"cylinder": {"center": [0, 0, 0], "radius": 0.5, "height": 3}, "name": "hole"}
    ]
  }
})";
}

}  // namespace hexsmooth
