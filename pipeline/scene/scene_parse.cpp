// The explicit scene format (docs/simulate.md): materials, pairs, particles, walls, box,
// gravity, timestep, duration, output, skin. (A sheared-layer scene is another format: layer/.)
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "scene/scene.hpp"
#include "scene/scene_json.hpp"
#include "util/did_you_mean.hpp"
#include "util/json_input.hpp"

namespace gsx::scene {
namespace {

using nlohmann::json;

struct Parser {
  JsonReader in;
  Scene scene;
  std::map<std::string, int> material_index;
  std::vector<std::string> material_names;

  explicit Parser(Diagnostics& d) : in(d) {}

  std::optional<int> material_ref(const json& value, const std::string& path) {
    const auto name = in.string(value, path);
    if (!name) return std::nullopt;
    const auto it = material_index.find(*name);
    if (it != material_index.end()) return it->second;
    for (const auto& m : material_names) {
      if (m == *name) return std::nullopt;  // defined but invalid: reported there
    }
    std::string reason = "unknown material \"" + *name + "\"";
    if (const auto hint = util::closest_match(*name, material_names)) {
      reason += " (did you mean \"" + *hint + "\"?)";
    } else if (!material_names.empty()) {
      reason += "; \"materials\" defines";
      for (const auto& m : material_names) reason += " \"" + m + "\"";
    }
    in.problem(path, reason);
    return std::nullopt;
  }

  void materials(const json& value, const std::string& path) {
    if (!in.object(value, path)) return;
    if (value.empty()) in.problem(path, "must define at least one material");
    for (const auto& [name, m] : value.items()) {
      const std::string p = child(path, name);
      if (!in.object(m, p)) continue;
      in.no_unknown_keys(m, p, {"youngs_modulus", "poisson_ratio", "density"});
      const json* y = in.member(m, p, "youngs_modulus", true);
      const json* nu = in.member(m, p, "poisson_ratio", true);
      const json* rho = in.member(m, p, "density", true);
      const auto yv = y ? in.quantity(*y, child(p, "youngs_modulus"), "Pa") : std::nullopt;
      const auto nuv = nu ? in.quantity(*nu, child(p, "poisson_ratio"), "") : std::nullopt;
      const auto rhov = rho ? in.quantity(*rho, child(p, "density"), "kg/m^3") : std::nullopt;
      material_names.push_back(name);
      if (!yv || !nuv || !rhov) continue;
      try {
        material_index[name] = scene.materials.add_material(name, {*yv, *nuv, *rhov});
      } catch (const dem::ConfigError& e) {
        in.problem(p, e.what());
      }
    }
  }

  void pairs(const json& value, const std::string& path) {
    if (!value.is_array()) {
      in.problem(path,
                 "must be an array of {\"materials\": [a, b], \"restitution\", \"friction\"}");
      return;
    }
    for (std::size_t k = 0; k < value.size(); ++k) {
      const std::string p = child(path, k);
      const json& e = value[k];
      if (!in.object(e, p)) continue;
      in.no_unknown_keys(e, p, {"materials", "restitution", "friction"});
      const json* names = in.member(e, p, "materials", true);
      const json* rest = in.member(e, p, "restitution", true);
      const json* fric = in.member(e, p, "friction", true);
      std::optional<int> a, b;
      if (names && names->is_array() && names->size() == 2) {
        a = material_ref((*names)[0], child(child(p, "materials"), 0));
        b = material_ref((*names)[1], child(child(p, "materials"), 1));
      } else if (names) {
        in.problem(child(p, "materials"), "must be an array of two material names");
      }
      const auto ev = rest ? in.quantity(*rest, child(p, "restitution"), "") : std::nullopt;
      const auto mv = fric ? in.quantity(*fric, child(p, "friction"), "") : std::nullopt;
      if (!a || !b || !ev || !mv) continue;
      try {
        scene.materials.set_pair(*a, *b, {*ev, *mv});
      } catch (const dem::ConfigError& err) {
        in.problem(p, err.what());
      }
    }
  }

  void particles(const json& value, const std::string& path) {
    if (!value.is_array()) {
      in.problem(path, "must be an array of particles");
      return;
    }
    for (std::size_t k = 0; k < value.size(); ++k) {
      const std::string p = child(path, k);
      const json& e = value[k];
      if (!in.object(e, p)) continue;
      in.no_unknown_keys(e, p, {"material", "radius", "position", "velocity", "angular_velocity"});
      dem::ParticleSpec s;
      bool ok = true;
      const json* mat = in.member(e, p, "material", true);
      const auto m = mat ? material_ref(*mat, child(p, "material")) : std::nullopt;
      ok = ok && m.has_value();
      if (m) s.material = *m;
      const json* r = in.member(e, p, "radius", true);
      const auto rv = r ? in.quantity(*r, child(p, "radius"), "m") : std::nullopt;
      if (rv && !(*rv > 0)) in.problem(child(p, "radius"), "must be > 0");
      ok = ok && rv && *rv > 0;
      if (rv) s.radius = *rv;
      if (const json* x = in.member(e, p, "position", true)) {
        const auto v = in.vector3(*x, child(p, "position"), "m");
        ok = ok && v.has_value();
        if (v) s.position = *v;
      } else {
        ok = false;
      }
      if (const json* x = in.member(e, p, "velocity", false)) {
        const auto v = in.vector3(*x, child(p, "velocity"), "m/s");
        ok = ok && v.has_value();
        if (v) s.velocity = *v;
      }
      if (const json* x = in.member(e, p, "angular_velocity", false)) {
        const auto v = in.vector3(*x, child(p, "angular_velocity"), "1/s");
        ok = ok && v.has_value();
        if (v) s.angular_velocity = *v;
      }
      if (ok) scene.particles.push_back(s);
    }
  }

  void walls(const json& value, const std::string& path) {
    if (!value.is_array()) {
      in.problem(path, "must be an array of walls");
      return;
    }
    for (std::size_t k = 0; k < value.size(); ++k) {
      const std::string p = child(path, k);
      const json& e = value[k];
      if (!in.object(e, p)) continue;
      in.no_unknown_keys(e, p, {"material", "point", "normal", "frictional"});
      dem::Wall w;
      bool ok = true;
      const json* mat = in.member(e, p, "material", true);
      const auto m = mat ? material_ref(*mat, child(p, "material")) : std::nullopt;
      ok = ok && m.has_value();
      if (m) w.material = *m;
      const json* point = in.member(e, p, "point", true);
      const auto pv = point ? in.vector3(*point, child(p, "point"), "m") : std::nullopt;
      ok = ok && pv.has_value();
      if (pv) w.point = *pv;
      const json* normal = in.member(e, p, "normal", true);
      const auto nv = normal ? in.vector3(*normal, child(p, "normal"), "") : std::nullopt;
      if (nv && !(nv->norm() > 0)) in.problem(child(p, "normal"), "must not be zero");
      ok = ok && nv && nv->norm() > 0;
      if (nv) w.normal = nv->normalized();
      if (const json* f = in.member(e, p, "frictional", false)) {
        const auto b = in.boolean(*f, child(p, "frictional"));
        ok = ok && b.has_value();
        if (b) w.frictional = *b;
      }
      if (ok) scene.walls.push_back(w);
    }
  }

  void box(const json& value, const std::string& path) {
    if (!in.object(value, path)) return;
    in.no_unknown_keys(value, path, {"lo", "hi", "periodic"});
    dem::Box b;
    const json* lo = in.member(value, path, "lo", true);
    const json* hi = in.member(value, path, "hi", true);
    const auto lov = lo ? in.vector3(*lo, child(path, "lo"), "m") : std::nullopt;
    const auto hiv = hi ? in.vector3(*hi, child(path, "hi"), "m") : std::nullopt;
    bool ok = lov && hiv;
    if (ok) {
      b.lo = *lov;
      b.hi = *hiv;
      for (int a = 0; a < 3; ++a) {
        if (!(b.hi[a] > b.lo[a])) {
          in.problem(child(child(path, "hi"), static_cast<std::size_t>(a)), "must exceed lo");
          ok = false;
        }
      }
    }
    if (const json* per = in.member(value, path, "periodic", false)) {
      if (per->is_array() && per->size() == 3) {
        for (std::size_t a = 0; a < 3; ++a) {
          const auto f = in.boolean((*per)[a], child(child(path, "periodic"), a));
          if (f) b.periodic[a] = *f;
          ok = ok && f.has_value();
        }
      } else {
        in.problem(child(path, "periodic"), "must be an array of 3 booleans");
        ok = false;
      }
    }
    if (ok) scene.box = b;
  }

  void output(const json& value, const std::string& path) {
    if (!in.object(value, path)) return;
    in.no_unknown_keys(value, path, {"every", "vtk"});
    if (const json* e = in.member(value, path, "every", false)) {
      const auto v = in.quantity(*e, child(path, "every"), "s");
      if (v && !(*v > 0)) in.problem(child(path, "every"), "must be > 0");
      if (v) scene.output_every = *v;
    }
    if (const json* vtk = in.member(value, path, "vtk", false)) {
      if (const auto v = in.boolean(*vtk, child(path, "vtk"))) scene.output_vtk = *v;
    }
  }

  // Checks that need several sections: pair coverage, timestep guardrail, box size, output.
  void cross_checks() {
    std::vector<bool> used(static_cast<std::size_t>(scene.materials.size()), false);
    for (const auto& p : scene.particles) used[p.material] = true;
    const int n = scene.materials.size();
    for (int a = 0; a < n; ++a) {
      if (!used[a]) continue;
      for (int b = a; b < n; ++b) {
        if (used[b] && !scene.materials.has_pair(a, b)) missing_pair(a, b);
      }
      for (const auto& w : scene.walls) {
        if (!scene.materials.has_pair(a, w.material)) missing_pair(a, w.material);
      }
    }
    if (scene.timestep > 0 && !scene.particles.empty()) {
      dem::Particles p;
      for (const auto& s : scene.particles) {
        p.position.push_back(s.position);
        p.radius.push_back(s.radius);
        p.material.push_back(s.material);
      }
      try {
        dem::check_timestep(scene.timestep, dem::timestep_limit(p, scene.materials),
                            scene.materials);
      } catch (const dem::ConfigError& e) {
        in.problem("/timestep", e.what());
      }
    }
    if (scene.box && !scene.particles.empty()) {
      double r_max = 0;
      for (const auto& s : scene.particles) r_max = std::max(r_max, s.radius);
      double skin = scene.skin > 0 ? scene.skin : 0.2 * r_max;
      for (std::size_t a = 0; a < 3; ++a) {
        const int ax = static_cast<int>(a);
        if (scene.box->periodic[a] &&
            scene.box->hi[ax] - scene.box->lo[ax] <= 2 * (2 * r_max + skin)) {
          in.problem(child("/box/periodic", a),
                     "a periodic axis must be longer than 2 x (largest diameter + skin)");
        }
      }
      // Along a periodic axis a position outside the box is wrapped into it; along the others
      // the engine has no image to put it in.
      for (std::size_t k = 0; k < scene.particles.size(); ++k) {
        for (int a = 0; a < 3; ++a) {
          const double x = scene.particles[k].position[a];
          if (scene.box->periodic[static_cast<std::size_t>(a)] ||
              (x >= scene.box->lo[a] && x <= scene.box->hi[a])) {
            continue;
          }
          in.problem(child(child("/particles", k), "position"),
                     fmt::format("{:g} m is outside the box along {} ({:g} to {:g} m), which is "
                                 "not periodic",
                                 x, "xyz"[a], scene.box->lo[a], scene.box->hi[a]));
        }
      }
    }
    if (scene.output_every > 0 && scene.timestep > 0 && scene.output_every < scene.timestep) {
      in.problem("/output/every", "must be at least one timestep");
    }
  }

  void missing_pair(int a, int b) {
    in.problem("/pairs", "no entry for materials \"" + scene.materials.name(a) + "\" and \"" +
                             scene.materials.name(b) +
                             "\", which touch in this scene (mixed pairs are never guessed)");
  }
};

}  // namespace

std::uint64_t Scene::steps() const {
  return timestep > 0 ? static_cast<std::uint64_t>(std::llround(duration / timestep)) : 0;
}

std::uint64_t Scene::output_interval() const {
  if (!(output_every > 0) || !(timestep > 0)) return 0;
  return std::max<std::uint64_t>(1,
                                 static_cast<std::uint64_t>(std::llround(output_every / timestep)));
}

Scene parse_scene(const json& document, Diagnostics& diagnostics) {
  Parser parser(diagnostics);
  JsonReader& in = parser.in;
  if (!in.object(document, "")) return {};
  const std::vector<std::string_view> allowed{"description", "materials", "pairs",   "particles",
                                              "walls",       "box",       "gravity", "timestep",
                                              "duration",    "output",    "skin"};
  for (const auto& [key, value] : document.items()) {
    bool known = false;
    std::vector<std::string> names;
    for (auto a : allowed) {
      known = known || a == key;
      names.emplace_back(a);
    }
    if (!known) {
      std::string reason = "unknown key";
      if (const auto hint = util::closest_match(key, names))
        reason += " (did you mean \"" + *hint + "\"?)";
      in.problem(child("", key), reason);
    }
  }
  if (const json* v = in.member(document, "", "description", false)) in.string(*v, "/description");
  if (const json* v = in.member(document, "", "materials", true))
    parser.materials(*v, "/materials");
  if (const json* v = in.member(document, "", "pairs", true)) parser.pairs(*v, "/pairs");
  if (const json* v = in.member(document, "", "particles", true)) {
    parser.particles(*v, "/particles");
    if (v->is_array() && v->empty()) in.problem("/particles", "is empty");
  }
  if (const json* v = in.member(document, "", "walls", false)) parser.walls(*v, "/walls");
  if (const json* v = in.member(document, "", "box", false)) parser.box(*v, "/box");
  if (const json* v = in.member(document, "", "gravity", false)) {
    if (const auto g = in.vector3(*v, "/gravity", "m/s^2")) parser.scene.gravity = *g;
  }
  if (const json* v = in.member(document, "", "timestep", true)) {
    const auto dt = in.quantity(*v, "/timestep", "s");
    if (dt && !(*dt > 0)) in.problem("/timestep", "must be > 0");
    if (dt) parser.scene.timestep = *dt;
  }
  if (const json* v = in.member(document, "", "duration", true)) {
    const auto t = in.quantity(*v, "/duration", "s");
    if (t && !(*t >= 0)) in.problem("/duration", "must be >= 0");
    if (t) parser.scene.duration = *t;
  }
  if (const json* v = in.member(document, "", "output", false)) parser.output(*v, "/output");
  if (const json* v = in.member(document, "", "skin", false)) {
    const auto s = in.quantity(*v, "/skin", "m");
    if (s && !(*s > 0)) in.problem("/skin", "must be > 0");
    if (s) parser.scene.skin = *s;
  }
  parser.cross_checks();
  return std::move(parser.scene);
}

InvalidScene::InvalidScene(const std::string& source, const Diagnostics& diagnostics)
    : std::runtime_error(std::to_string(diagnostics.items().size()) + " problem(s) in " + source +
                         ":\n" + diagnostics.format(source)),
      diagnostics_(diagnostics) {}

Scene load_scene(const std::filesystem::path& path) {
  Diagnostics diagnostics;
  std::ifstream file(path);
  if (!file) {
    diagnostics.add("/", "cannot read the file");
    throw InvalidScene(path.string(), diagnostics);
  }
  std::stringstream text;
  text << file.rdbuf();
  json document;
  try {
    document = util::parse_user_json(text.str());
  } catch (const util::JsonInputError& e) {
    diagnostics.add(e.pointer(), e.what());
    throw InvalidScene(path.string(), diagnostics);
  }
  Scene scene = parse_scene(document, diagnostics);
  if (!diagnostics.empty()) throw InvalidScene(path.string(), diagnostics);
  return scene;
}

}  // namespace gsx::scene
