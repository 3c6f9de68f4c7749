#include "geometry/geometry.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "util/errors.hpp"

extern "C" {
#include "common/geometry.h"
}

namespace hexsmooth {

double Geometry::eval(const double p[3], double grad[3], int* surface) const {
  return hs_geom_eval(program.data(), count, p, grad, surface);
}

double Geometry::face(int surface, const double p[3], double grad[3]) const {
  return hs_geom_face(program.data(), count, surface, p, grad);
}

namespace {

using nlohmann::json;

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
  if (sin_t < 1e-15) {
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
    throw InputError(origin_ + ": " + (where.empty() ? "" : where + ": ") + msg);
  }

  double number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "expected a number, found " + j.dump());
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(where, "not a finite number");
    return v;
  }
  double positive(const json& j, const std::string& where) const {
    const double v = number(j, where);
    if (!(v > 0)) fail(where, "must be positive, found " + j.dump());
    return v;
  }
  void vec3(const json& j, const std::string& where, double out[3]) const {
    if (!j.is_array() || j.size() != 3) fail(where, "expected [x, y, z], found " + j.dump());
    for (int a = 0; a < 3; ++a) out[a] = number(j[a], where + "/" + std::to_string(a));
  }
  void nonzero3(const json& j, const std::string& where, double out[3]) const {
    vec3(j, where, out);
    if (out[0] == 0 && out[1] == 0 && out[2] == 0) fail(where, "the vector must not be zero");
  }

  // Emits the postfix program of a node; returns its world bounding box.
  void node(const json& j, const std::string& where, const Similarity& parent, double lo[3],
            double hi[3]) {
    if (!j.is_object()) fail(where, "expected an object, found " + j.dump());
    Similarity scale, rotate, translate;
    static const char* kShapes[] = {"sphere",    "box",   "cylinder",     "cone",      "torus",
                                    "halfspace", "union", "intersection", "difference"};
    std::string shape;
    for (const auto& [key, value] : j.items()) {
      bool known_shape = false;
      for (const char* s : kShapes) known_shape |= key == s;
      if (known_shape) {
        if (!shape.empty()) fail(where, "both '" + shape + "' and '" + key + "' in one node");
        shape = key;
      } else if (key == "translate") {
        vec3(value, where + "/translate", translate.t);
      } else if (key == "rotate") {
        if (!value.is_object() || !value.contains("axis") || !value.contains("degrees") ||
            value.size() != 2)
          fail(where + "/rotate", "expected {\"axis\": [x, y, z], \"degrees\": d}");
        double axis[3];
        nonzero3(value["axis"], where + "/rotate/axis", axis);
        rotate = rotation(axis, number(value["degrees"], where + "/rotate/degrees") * M_PI / 180);
      } else if (key == "scale") {
        scale.s = positive(value, where + "/scale");
      } else if (key != "name" && key != "surfaces") {
        fail(where, "unknown key '" + key + "'");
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
  void emit_op(int op) {
    std::vector<double> ins(HS_GEOM_STRIDE, 0.0);
    ins[0] = op;
    g_.program.insert(g_.program.end(), ins.begin(), ins.end());
    ++g_.count;
  }

  void primitive(const std::string& kind, const json& body, const std::string& where, const json& j,
                 const Similarity& frame, double lo[3], double hi[3]) {
    if (!body.is_object()) fail(where, "expected an object of parameters");
    auto need = [&](const char* key) -> const json& {
      if (!body.contains(key)) fail(where, std::string("missing '") + key + "'");
      return body[key];
    };
    auto check_keys = [&](std::initializer_list<const char*> allowed) {
      for (const auto& [key, v] : body.items()) {
        bool ok = false;
        for (const char* a : allowed) ok |= key == a;
        if (!ok) fail(where, "unknown key '" + key + "' for " + kind);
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
      nonzero3(need("normal"), where + "/normal", axis);
      prim = HS_PRIM_HALFSPACE;
      ext[0] = ext[1] = ext[2] = INFINITY;
    } else {
      if (body.contains("center")) vec3(body["center"], where + "/center", place.t);
      if (body.contains("axis")) nonzero3(body["axis"], where + "/axis", axis);
      if (kind == "sphere") {
        check_keys({"center", "radius"});
        prim = HS_PRIM_SPHERE;
        par[0] = positive(need("radius"), where + "/radius");
        ext[0] = ext[1] = ext[2] = par[0];
        volume = 4.0 / 3.0 * M_PI * std::pow(par[0], 3);
      } else if (kind == "box") {
        check_keys({"center", "size"});
        prim = HS_PRIM_BOX;
        vec3(need("size"), where + "/size", ext);
        for (int a = 0; a < 3; ++a) {
          if (!(ext[a] > 0)) fail(where + "/size", "sizes must be positive");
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

    std::vector<double> ins(HS_GEOM_STRIDE, 0.0);
    ins[0] = HS_GEOM_PRIMITIVE;
    ins[1] = prim;
    ins[2] = g_.surfaces();
    for (int r = 0; r < 3; ++r)  // world-to-local rotation = R^T
      for (int c = 0; c < 3; ++c) ins[3 + 3 * r + c] = world.R[3 * c + r];
    for (int a = 0; a < 3; ++a) ins[12 + a] = world.t[a];
    ins[15] = world.s;
    for (int k = 0; k < 6; ++k) ins[16 + k] = par[k];
    g_.program.insert(g_.program.end(), ins.begin(), ins.end());
    ++g_.count;
    ++primitives;
    single_volume = volume < 0 ? -1 : volume * world.s * world.s * world.s;

    // Surface names: the node's "surfaces" list, else "<name>.<face>".
    static const char* kFaces[6][6] = {{""},
                                       {"-x", "+x", "-y", "+y", "-z", "+z"},
                                       {"side", "bottom", "top"},
                                       {"side", "base"},
                                       {""},
                                       {""}};
    const int n = hs_prim_surface_count(prim);
    const std::string base = j.contains("name") && j["name"].is_string()
                                 ? j["name"].get<std::string>()
                                 : kind + std::to_string(primitives);
    if (j.contains("surfaces")) {
      const json& names = j["surfaces"];
      if (!names.is_array() || int(names.size()) != n)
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

}  // namespace

Geometry parse_geometry(const std::string& text, const std::string& origin) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    const auto [line, col] = line_column(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    const size_t cut = what.find(": syntax error");
    if (cut != std::string::npos) what = what.substr(cut + 2);
    throw InputError(origin + ":" + std::to_string(line) + ":" + std::to_string(col) +
                     ": malformed JSON (" + what + ")");
  }
  Geometry g;
  Parser p(origin, g);
  if (!doc.is_object()) p.fail("", "expected an object with a \"geometry\"");
  for (const auto& [key, v] : doc.items())
    if (key != "name" && key != "geometry" && key != "volume" && key != "description")
      p.fail("", "unknown key '" + key + "' (expected name, description, geometry, volume)");
  if (!doc.contains("geometry")) p.fail("", "no \"geometry\"");
  g.name = doc.value("name", std::string("geometry"));
  double lo[3], hi[3];
  p.node(doc["geometry"], "/geometry", Similarity{}, lo, hi);
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(lo[a]) || !std::isfinite(hi[a]))
      p.fail("/geometry", "the volume is unbounded (intersect half-spaces with a bounded shape)");
    if (!(hi[a] > lo[a]))
      p.fail("/geometry", "the volume is empty (its bounding box has no extent)");
    g.lo[a] = lo[a], g.hi[a] = hi[a];
  }
  if (doc.contains("volume"))
    g.volume = p.positive(doc["volume"], "/volume");
  else if (p.primitives == 1)
    g.volume = p.single_volume;
  return g;
}

Geometry load_geometry(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path + ": cannot open file");
  std::stringstream s;
  s << f.rdbuf();
  return parse_geometry(s.str(), path);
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
