// Reads a case file into a Case, reporting every problem at once (docs/case-format.md).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "muppm/io/case.hpp"
#include "muppm/io/output_fields.hpp"
#include "muppm/parallel/distributed_solve.hpp"
#include "muppm/physics/solid_model.hpp"

namespace muppm {

long Case::layer_rows() const { return std::max<long>(1, static_cast<long>(std::ceil(horizon / spacing - 1e-6))); }

GridSpec Case::grid() const {
  GridSpec g;
  g.spacing = spacing;
  g.points = points;
  g.box = box;
  g.thickness = thickness;
  g.layer_rows = layer_rows();
  for (const auto& r : regions)
    if (r.remove) g.removed.push_back(r);
  for (const auto& b : boundaries) {
    g.layers.push_back({b.face, b.symmetry, b.reflects_displacement(), std::nullopt});
    if (!b.region.empty()) g.layers.back().region = *find_region(b.region);
  }
  return g;
}

namespace {

const char* axis_names = "xyz";

std::optional<int> component_index(const std::string& name, int dim) {
  for (int a = 0; a < dim; ++a)
    if (name.size() == 1 && name[0] == axis_names[a]) return a;
  return std::nullopt;
}

std::optional<Face> face_from_name(const std::string& name, int dim) {
  static const std::vector<std::pair<std::string, Face>> faces = {
      {"left", {0, -1, "left"}}, {"right", {0, +1, "right"}}, {"bottom", {1, -1, "bottom"}}, {"top", {1, +1, "top"}},
      {"back", {2, -1, "back"}}, {"front", {2, +1, "front"}}, {"-x", {0, -1, "left"}},       {"+x", {0, +1, "right"}},
      {"-y", {1, -1, "bottom"}}, {"+y", {1, +1, "top"}},      {"-z", {2, -1, "back"}},       {"+z", {2, +1, "front"}}};
  for (const auto& [n, f] : faces)
    if (n == name && f.axis < dim) return f;
  return std::nullopt;
}

class CaseReader {
 public:
  CaseReader(YAML::Node root, std::string file) : file_(std::move(file)), root_(root, "", diag_) {}

  Case read() {
    c_.file = file_;
    c_.name = root_.string("name", std::filesystem::path(file_).stem().string());
    root_.maybe_string("description");
    read_dimension();
    if (dim_ok_) {
      read_domain();
      read_horizon();
      read_material();
      read_fluid();
      read_gravity();
      read_regions();
      read_boundaries();
      read_region_loads();
      read_initial();
      read_fracture();
      read_time();
      read_output();
      check_fluid_keys();
    }
    root_.finish();
    if (!diag_.ok()) throw CaseError(file_, diag_.issues());
    c_.resolved = root_.node();
    return c_;
  }

 private:
  int dim() const { return c_.dim; }

  void read_dimension() {
    auto d = root_.maybe_integer("dimension");
    if (!d) {
      if (!root_.has("dimension")) root_.error("dimension", "required key is missing (2 or 3)");
      return;
    }
    if (*d != 2 && *d != 3) {
      root_.error("dimension", fmt::format("must be 2 or 3, got {}", *d));
      return;
    }
    c_.dim = static_cast<int>(*d);
    dim_ok_ = true;
  }

  std::optional<Triple> read_vector(NodeReader& r, const std::string& key) {
    auto values = r.maybe_numbers(key, static_cast<std::size_t>(dim()));
    if (!values) return std::nullopt;
    Triple t{0, 0, 0};
    for (int a = 0; a < dim(); ++a) t[a] = (*values)[a];
    return t;
  }

  // A vector that must be given (an error names the key when it is missing).
  void read_required_vector(NodeReader& r, const std::string& key, Triple& out) {
    if (auto v = read_vector(r, key))
      out = *v;
    else if (!r.has(key))
      r.error(key, "required key is missing");
  }

  // A 3-D disk pre-crack {centre, normal, radius} (a penny crack).
  void read_disk(NodeReader& p, Precrack& crack) {
    read_required_vector(p, "centre", crack.origin);
    read_required_vector(p, "normal", crack.normal);
    crack.radius = p.number("radius", 0.0);
    p.require_positive("radius", crack.radius);
    if (p.has("normal") && std::hypot(crack.normal[0], crack.normal[1], crack.normal[2]) <= 0.0)
      p.error("normal", "a disk pre-crack needs a non-zero normal");
  }

  // A rotation: a number in 2-D (about z), a list of 3 in 3-D.
  std::optional<Triple> read_rotation(NodeReader& r, const std::string& key) {
    if (!r.has(key)) {
      r.mark_known(key);
      return std::nullopt;
    }
    if (dim() == 2) {
      auto v = r.maybe_number(key);
      if (!v) return std::nullopt;
      return Triple{*v, 0, 0};
    }
    auto values = r.maybe_numbers(key, 3);
    if (!values) return std::nullopt;
    return Triple{(*values)[0], (*values)[1], (*values)[2]};
  }

  std::optional<Box> read_box(NodeReader& parent, const std::string& key) {
    if (!parent.has(key)) {
      parent.mark_known(key);
      parent.error(key, "required key is missing ({min: [...], max: [...]})");
      return std::nullopt;
    }
    NodeReader r = parent.child(key);
    auto lo = read_vector(r, "min");
    auto hi = read_vector(r, "max");
    if (!r.has("min")) r.error("min", "required key is missing");
    if (!r.has("max")) r.error("max", "required key is missing");
    r.finish();
    if (!lo || !hi) return std::nullopt;
    Box b{*lo, *hi};
    for (int a = 0; a < dim(); ++a)
      if (!(b.max[a] > b.min[a])) {
        r.error("max", fmt::format("max must exceed min along {}", axis_names[a]));
        return std::nullopt;
      }
    return b;
  }

  void read_domain() {
    NodeReader r = root_.child("domain");
    auto box = read_box(r, "box");
    auto spacing = r.maybe_number("spacing");
    auto points = r.maybe_numbers("points", static_cast<std::size_t>(dim()));
    // What a resolved case says of the grid: ignored on input, written again below from points.
    r.mark_known("spacing_resolved");
    if (r.has("spacing_resolved")) r.node().remove("spacing_resolved");
    if (dim() == 2) {
      c_.thickness = r.number("thickness", 1.0);
      r.require_positive("thickness", c_.thickness);
    } else if (r.has("thickness")) {
      r.mark_known("thickness");
      r.error("thickness", "only 2-D cases have a thickness");
    }
    if (spacing.has_value() == points.has_value()) {
      if (!r.has("spacing") && !r.has("points"))
        r.error("spacing", "give either spacing or points");
      else if (spacing && points)
        r.error("points", "give either spacing or points, not both");
    }
    r.finish();
    if (!box) return;
    c_.box = *box;
    if (spacing) {
      if (!r.require_positive("spacing", *spacing)) return;
      c_.spacing = *spacing;
      for (int a = 0; a < dim(); ++a) {
        double length = box->max[a] - box->min[a];
        long n = std::lround(length / *spacing);
        if (n < 1 || std::abs(n * *spacing - length) > 1e-6 * length) {
          r.error("spacing", fmt::format("box length {} along {} is not a whole number of spacings {} "
                                         "(use domain.points to give the point counts)",
                                         length, axis_names[a], *spacing));
          return;
        }
        c_.points[a] = n;
      }
    } else if (points) {
      for (int a = 0; a < dim(); ++a) {
        double n = (*points)[a];
        if (n < 1 || std::floor(n) != n) {
          r.error("points", "point counts must be positive integers");
          return;
        }
        c_.points[a] = static_cast<long>(n);
      }
      c_.spacing = (box->max[0] - box->min[0]) / c_.points[0];
      for (int a = 1; a < dim(); ++a) {
        double s = (box->max[a] - box->min[a]) / c_.points[a];
        if (std::abs(s - c_.spacing) > 1e-9 * c_.spacing) {
          r.error("points",
                  fmt::format("the grid must be uniform: spacing {} along x but {} along {}", c_.spacing, s, axis_names[a]));
          return;
        }
      }
      r.node()["spacing_resolved"] = c_.spacing;
      r.mark_known("spacing_resolved");
    }
    domain_ok_ = c_.spacing > 0;
  }

  void read_horizon() {
    root_.mark_known("horizon");
    if (!root_.has("horizon")) {
      root_.error("horizon", "required key is missing ({length: L} or {factor: F} times the spacing)");
      return;
    }
    if (root_.raw("horizon").IsScalar()) {
      auto v = root_.maybe_number("horizon");
      if (v) c_.horizon = *v;
    } else {
      NodeReader r = root_.child("horizon");
      auto length = r.maybe_number("length");
      auto factor = r.maybe_number("factor");
      if (length.has_value() == factor.has_value()) r.error("length", "give either length or factor");
      r.finish();
      if (length) c_.horizon = *length;
      if (factor && domain_ok_) c_.horizon = *factor * c_.spacing;
    }
    if (!(c_.horizon > 0)) {
      if (domain_ok_ || c_.horizon != 0) root_.error("horizon", "must be positive");
      return;
    }
    if (domain_ok_ && c_.horizon < c_.spacing * (1.0 - 1e-9))
      root_.error("horizon", fmt::format("horizon {} m is smaller than the grid spacing {} m: points would have no family",
                                         c_.horizon, c_.spacing));
  }

  // A positive length whose default follows from the horizon: after a domain or horizon error the
  // default is unknown (0), and that earlier error is the one to report, not a "must be positive" it
  // causes.
  double positive_length(NodeReader& r, const std::string& key, double default_value) {
    bool given = r.has(key);
    double value = r.number(key, default_value);
    if (given || c_.horizon > 0.0) r.require_positive(key, value);
    return value;
  }

  void read_material() {
    if (!root_.has("material")) {
      root_.mark_known("material");
      root_.error("material", "required section is missing");
      return;
    }
    NodeReader r = root_.child("material");
    MaterialSpec& m = c_.material;
    m.model = r.string("model", "micropolar_elastic");
    auto model = solid_model_registry().find(m.model);
    if (model == solid_model_registry().end()) {
      std::vector<std::string> known;
      for (const auto& [name, entry] : solid_model_registry()) known.push_back(name);
      r.error("model", fmt::format("unknown material model '{}' (the models: {})", m.model, fmt::join(known, ", ")));
    }

    auto E = r.maybe_number("youngs_modulus");
    auto nu = r.maybe_number("poissons_ratio");
    auto K = r.maybe_number("bulk_modulus");
    auto G = r.maybe_number("shear_modulus");
    bool has_e = r.has("youngs_modulus") || r.has("poissons_ratio");
    bool has_k = r.has("bulk_modulus") || r.has("shear_modulus");
    if (has_e && has_k) {
      r.error("bulk_modulus", "give either (youngs_modulus, poissons_ratio) or (bulk_modulus, shear_modulus), not both");
    } else if (has_e) {
      if (!r.has("youngs_modulus")) r.error("youngs_modulus", "required with poissons_ratio");
      if (!r.has("poissons_ratio")) r.error("poissons_ratio", "required with youngs_modulus");
      bool ok = E && nu && r.require_positive("youngs_modulus", *E) & r.require_range("poissons_ratio", *nu, -1.0, 0.5, true);
      if (ok) {
        m.shear = *E / (2.0 * (1.0 + *nu));
        m.lambda = *E * *nu / ((1.0 + *nu) * (1.0 - 2.0 * *nu));
      }
    } else if (has_k) {
      if (!r.has("bulk_modulus")) r.error("bulk_modulus", "required with shear_modulus");
      if (!r.has("shear_modulus")) r.error("shear_modulus", "required with bulk_modulus");
      bool ok = K && G && r.require_positive("bulk_modulus", *K) & r.require_positive("shear_modulus", *G);
      if (ok) {
        m.shear = *G;
        m.lambda = *K - 2.0 * *G / 3.0;
      }
    } else {
      r.error("youngs_modulus",
              "missing elastic moduli: give youngs_modulus and poissons_ratio, or bulk_modulus and shear_modulus");
    }
    m.cosserat_shear = r.number("cosserat_shear_modulus", 0.0);
    r.require_non_negative("cosserat_shear_modulus", m.cosserat_shear);
    m.cosserat_length = positive_length(r, "cosserat_length", c_.horizon);
    m.stabilization = r.number("stabilization", 0.5);
    r.require_non_negative("stabilization", m.stabilization);
    m.solid_density = r.required_number("solid_density");
    r.require_positive("solid_density", m.solid_density);
    m.porosity = r.number("porosity", 0.0);
    r.require_range("porosity", m.porosity, 0.0, 1.0, true);
    m.micro_inertia_length = positive_length(r, "micro_inertia_length", m.cosserat_length / std::sqrt(6.0));
    if (model != solid_model_registry().end()) model->second.read_extra(r, m);
    r.finish();
  }

  void read_gravity() {
    auto g = read_vector(root_, "gravity");
    if (g) c_.gravity = *g;
  }

  void read_regions() {
    if (!root_.has("regions")) {
      root_.mark_known("regions");
      return;
    }
    NodeReader regions = root_.child("regions");
    for (const auto& entry : regions.node()) {
      std::string name = entry.first.Scalar();
      regions.mark_known(name);
      if (name == "all") {
        regions.error(name, "'all' is reserved for the whole body");
        continue;
      }
      NodeReader r = regions.child(name);
      Region region;
      region.name = name;
      read_region_shape(r, region);
      region.remove = r.boolean("remove", false);
      region.no_fail = r.boolean("no_fail", false);
      if (region.remove && region.shape == Region::Shape::points)
        r.error("remove", "a list of points cannot be removed (their ids are given after the points are generated)");
      r.finish();
      c_.regions.push_back(region);
    }
  }

  // One of box, cylinder, half_space, points (docs/case-format.md, `regions`).
  void read_region_shape(NodeReader& r, Region& region) {
    const char* shapes[] = {"box", "cylinder", "half_space", "points"};
    int given = 0;
    for (const char* key : shapes) given += r.has(key) ? 1 : 0;
    if (given != 1) {
      for (const char* key : shapes) r.mark_known(key);
      r.error(given == 0 ? "box" : "points",
              fmt::format("a region has one shape: box, cylinder, half_space or points ({} given)", given));
      return;
    }
    if (r.has("box")) {
      if (auto box = read_box(r, "box")) region.box = *box;
    } else if (r.has("cylinder")) {
      region.shape = Region::Shape::cylinder;
      NodeReader c = r.child("cylinder");
      read_required_vector(c, "center", region.center);
      region.radius = c.required_number("radius");
      c.require_positive("radius", region.radius);
      const std::string axis = c.string("axis", "z");
      const auto a = axis == "z" && dim() == 2 ? std::optional<int>(2) : component_index(axis, dim());
      if (!a || (dim() == 2 && *a != 2))
        c.error("axis", fmt::format("the cylinder's axis is x, y or z (in 2-D z: a disc), not '{}'", axis));
      else
        region.axis = *a;
      region.length = c.number("length", 0.0);
      c.require_non_negative("length", region.length);
      c.finish();
    } else if (r.has("half_space")) {
      region.shape = Region::Shape::half_space;
      NodeReader h = r.child("half_space");
      read_required_vector(h, "point", region.center);
      const auto normal = read_vector(h, "normal");
      const double norm =
          normal ? std::sqrt((*normal)[0] * (*normal)[0] + (*normal)[1] * (*normal)[1] + (*normal)[2] * (*normal)[2]) : 0.0;
      if (!(norm > 0.0))
        h.error("normal", "required: a vector that is not zero (the side it points to is in the region)");
      else
        for (int a = 0; a < 3; ++a) region.normal[a] = (*normal)[a] / norm;
      h.finish();
    } else {
      region.shape = Region::Shape::points;
      const auto ids = r.maybe_numbers("points");
      for (const double id : ids.value_or(std::vector<double>{})) {
        if (!(id >= 0.0) || id != std::floor(id)) {
          r.error("points", fmt::format("point ids are whole numbers from 0 (a snapshot's point_id), not {}", id));
          break;
        }
        region.ids.push_back(static_cast<long>(id));
      }
      std::sort(region.ids.begin(), region.ids.end());
      if (ids && ids->empty()) r.error("points", "the list of point ids is empty");
    }
  }

  void read_component_loads(NodeReader& parent, const std::string& key, LoadKind kind, std::vector<ComponentLoad>& loads,
                            std::vector<int>& claimed) {
    if (!parent.has(key)) {
      parent.mark_known(key);
      return;
    }
    NodeReader r = parent.child(key);
    for (const auto& entry : r.node()) {
      std::string comp = entry.first.Scalar();
      auto a = component_index(comp, dim());
      if (!a) continue;  // reported by finish() as unknown
      TimeFunctionPtr fn = read_time_function(r, comp);
      if (claimed[*a]) {
        r.error(comp, "this component already has a load in this entry");
        continue;
      }
      claimed[*a] = 1;
      loads.push_back({kind, *a, fn});
    }
    r.finish();
  }

  void read_boundaries() {
    for (NodeReader& r : root_.sequence("boundaries")) {
      BoundarySpec b;
      std::string face_name = r.string("face", "");
      auto face = face_from_name(face_name, dim());
      if (!face) {
        r.error("face",
                fmt::format("unknown face '{}' (left, right, bottom, top{})", face_name, dim() == 3 ? ", back, front" : ""));
      } else {
        b.face = *face;
      }
      r.mark_known("region");
      if (r.has("region")) b.region = r.string("region", "");  // absent: the whole face
      if (!b.region.empty() && !c_.find_region(b.region)) r.error("region", fmt::format("no region named '{}'", b.region));
      if (face)
        for (const auto& other : c_.boundaries)
          if (other.face.axis == face->axis && other.face.side == face->side && (b.region.empty() || other.region.empty()))
            r.error("face", fmt::format("face '{}' appears twice; list all its loads in one entry, or give each entry a "
                                        "region (its part of the face)",
                                        face->name));
      std::vector<int> claimed(3, 0);
      read_component_loads(r, "traction", LoadKind::traction, b.loads, claimed);
      read_component_loads(r, "displacement", LoadKind::displacement, b.loads, claimed);
      read_component_loads(r, "velocity", LoadKind::velocity, b.loads, claimed);
      r.mark_known("pressure");
      r.mark_known("flux");
      if (r.has("pressure")) b.pressure = read_time_function(r, "pressure");
      if (r.has("flux")) b.flux = read_time_function(r, "flux");
      if (b.pressure && b.flux) r.error("flux", "a face takes either a pressure or a flux, not both");
      if ((b.pressure || b.flux) && !c_.fluid.enabled)
        r.error(b.pressure ? "pressure" : "flux", "pore-water boundary conditions need the 'fluid' section");
      b.symmetry = r.boolean("symmetry", false);
      if (b.symmetry && (!b.loads.empty() || b.pressure || b.flux))
        r.error("symmetry", "a symmetry face takes no other load (its layer mirrors the body)");
      if (b.symmetry && !b.region.empty()) r.error("region", "a symmetry plane is the whole face (no region)");
      if (b.loads.empty() && !b.pressure && !b.flux && !b.symmetry)
        r.error("face", "a boundary needs a traction, displacement, velocity, pressure, flux or symmetry: true");
      read_face_method(r, b);
      r.finish();
      if (face) c_.boundaries.push_back(b);
    }
  }

  // Loads on the body points of a region (docs/case-format.md, `loads`).
  void read_region_loads() {
    for (NodeReader& r : root_.sequence("loads")) {
      RegionLoadSpec l;
      l.region = r.string("region", "all");
      if (l.region != "all" && !c_.find_region(l.region)) r.error("region", fmt::format("no region named '{}'", l.region));
      std::vector<int> claimed(3, 0), claimed_force(3, 0);
      read_component_loads(r, "displacement", LoadKind::displacement, l.loads, claimed);
      read_component_loads(r, "velocity", LoadKind::velocity, l.loads, claimed);
      read_component_loads(r, "body_force", LoadKind::body_force, l.loads, claimed_force);
      r.mark_known("pressure");
      if (r.has("pressure")) {
        l.pressure = read_time_function(r, "pressure");
        if (!c_.fluid.enabled || !c_.fluid.bulk_water)
          r.error("pressure", "a prescribed pore pressure needs the 'fluid' section with bulk water");
      }
      if (l.loads.empty() && !l.pressure) r.error("region", "a load needs a displacement, velocity, body_force or pressure");
      r.finish();
      c_.region_loads.push_back(std::move(l));
    }
  }

  // method (reflection | layer), and with pore water permeable and traction_free (formulation.md §7).
  void read_face_method(NodeReader& r, BoundarySpec& b) {
    bool has_displacement = false;
    for (const auto& l : b.loads) has_displacement = has_displacement || l.kind == LoadKind::displacement;
    if (b.pressure || has_displacement) {
      const bool given = r.has("method");
      const std::string method = r.string("method", "reflection");
      if (method != "reflection" && method != "layer")
        r.error("method", fmt::format("unknown method '{}' (reflection: the body's values reflected about the face, second "
                                      "order; layer: the value prescribed on the layer's points)",
                                      method));
      b.reflected = method == "reflection";
      if (given && b.reflected && has_displacement && !b.pressure && !b.reflects_displacement())
        r.error("method",
                "a displacement is reflected only on a roller (the face's normal component its only load): this "
                "face's layer holds its displacement on its points (use method: layer)");
    } else if (r.has("method")) {
      r.mark_known("method");
      r.error("method", "method applies to a face with a prescribed pressure or displacement");
    }
    const bool water = b.pressure || b.flux;
    if (!c_.fluid.enabled || b.symmetry) {
      for (const char* key : {"permeable", "traction_free"})
        if (r.has(key)) {
          r.mark_known(key);
          r.error(key, b.symmetry ? "a symmetry face neither passes water nor carries load (its layer mirrors the body)"
                                  : "applies to a case with pore water (the 'fluid' section)");
        }
      b.permeable = !b.symmetry;
      return;
    }
    b.permeable = r.boolean("permeable", water);
    if (!b.permeable && water) r.error("permeable", "a face with a pressure or a flux passes water (permeable: true)");
    b.traction_free = r.boolean("traction_free", water && b.loads.empty());
    if (b.traction_free && !b.loads.empty())
      r.error("traction_free", "a face with a traction, displacement or velocity carries load (traction_free: false)");
    if (b.traction_free && !water)
      r.error("traction_free",
              "a traction-free face without a pressure or flux would carry nothing: give it a pressure or "
              "leave it out (a face without a boundary entry is free)");
  }

  void read_initial() {
    for (NodeReader& r : root_.sequence("initial")) {
      InitialSpec s;
      s.region = r.string("region", "all");
      if (s.region != "all" && !c_.find_region(s.region)) r.error("region", fmt::format("no region named '{}'", s.region));
      s.displacement = read_vector(r, "displacement");
      s.velocity = read_vector(r, "velocity");
      s.micro_rotation = read_rotation(r, "micro_rotation");
      s.angular_velocity = read_rotation(r, "angular_velocity");
      read_initial_stress(r, s);
      s.pressure = r.maybe_number("pressure");
      s.fracture_pressure = r.maybe_number("fracture_pressure");
      for (const char* key : {"pressure", "fracture_pressure"})
        if (r.has(key) && !c_.fluid.enabled) r.error(key, "an initial pore pressure needs the 'fluid' section");
      if (s.effective_stress_balances_pressure && !c_.fluid.enabled)
        r.error("effective_stress", "zero_total_stress needs the 'fluid' section (it balances the pore pressure)");
      r.finish();
      c_.initial.push_back(s);
    }
  }

  // effective_stress: a number (isotropic) or a dim x dim list of rows.
  void read_initial_stress(NodeReader& r, InitialSpec& s) {
    r.mark_known("effective_stress");
    if (!r.has("effective_stress")) return;
    YAML::Node node = r.raw("effective_stress");
    std::array<double, 9> sigma{};
    if (node.IsScalar() && node.Scalar() == "zero_total_stress") {
      s.effective_stress_balances_pressure = true;
      return;
    }
    if (node.IsScalar()) {
      auto v = r.maybe_number("effective_stress");
      if (!v) return;
      sigma[0] = sigma[4] = sigma[8] = *v;
    } else {
      bool ok = node.IsSequence() && node.size() == static_cast<std::size_t>(dim());
      for (int a = 0; ok && a < dim(); ++a) {
        ok = node[a].IsSequence() && node[a].size() == static_cast<std::size_t>(dim());
        for (int b = 0; ok && b < dim(); ++b) {
          auto v = parse_number(node[a][b]);
          ok = v.has_value();
          if (ok) sigma[3 * a + b] = *v;
        }
      }
      if (!ok) {
        r.error("effective_stress", fmt::format("expected a number or a {0}x{0} list of rows", dim()));
        return;
      }
    }
    s.effective_stress = sigma;
  }

  void read_fracture() {
    root_.mark_known("fracture");
    if (!root_.has("fracture")) return;
    NodeReader r = root_.child("fracture");
    FractureSpec& f = c_.fracture;
    f.enabled = true;
    f.energy_release_rate = r.required_number("energy_release_rate");
    r.require_positive("energy_release_rate", f.energy_release_rate);
    f.critical_damage = r.number("critical_damage", 0.35);
    r.require_range("critical_damage", f.critical_damage, 0.0, 1.0);
    const std::string calibration = r.string("calibration", "continuum");
    if (calibration != "grid" && calibration != "continuum")
      r.error("calibration", fmt::format("unknown calibration '{}' (grid or continuum)", calibration));
    f.grid_calibrated = calibration == "grid";
    const std::string width = r.string("crack_width", "bond_mean");
    if (width != "bond_mean" && width != "normal")
      r.error("crack_width", fmt::format("unknown crack width '{}' (bond_mean or normal)", width));
    f.normal_opening = width == "normal";
    // Default: with the quasi-static solid, where a pressurised crack is driven (the correction is a
    // static superposition); a dynamic run keeps the paper's (44): there closing faces pressurise
    // their water in transients, and counting from that state broke 3.6 x the bonds of Example 3.
    const YAML::Node raw = root_.node();
    const YAML::Node time = raw["time"];
    const bool quasi_static = time && time.IsMap() && time["quasi_static"];
    f.crack_pressure_reference = r.boolean("crack_pressure_reference", quasi_static);
    f.confining_stress = r.number("confining_stress", 0.0);
    r.require_non_negative("confining_stress", f.confining_stress);
    if (f.confining_stress > 0.0 && !(c_.fluid.enabled && f.crack_pressure_reference))  // it would do nothing
      r.error("confining_stress",
              "a confining stress sets the reference of crack_pressure_reference, which needs the 'fluid' section and is "
              "on by default only with time.quasi_static; set fracture.crack_pressure_reference: true or drop this key");
    f.contact = r.boolean("contact", false);
    for (NodeReader& p : r.sequence("precracks")) {
      Precrack crack;
      if (dim() == 2) {
        auto from = read_vector(p, "from");
        auto to = read_vector(p, "to");
        if (!p.has("from")) p.error("from", "required key is missing");
        if (!p.has("to")) p.error("to", "required key is missing");
        if (from && to) {
          crack.origin = *from;
          for (int a = 0; a < 2; ++a) crack.edge_a[a] = (*to)[a] - (*from)[a];
          if (std::hypot(crack.edge_a[0], crack.edge_a[1]) <= 0) p.error("to", "a pre-crack needs two distinct ends");
        }
      } else if (p.has("radius")) {
        read_disk(p, crack);
      } else {
        auto origin = read_vector(p, "origin");
        auto ea = read_vector(p, "edge_a");
        auto eb = read_vector(p, "edge_b");
        for (const char* k : {"origin", "edge_a", "edge_b"})
          if (!p.has(k))
            p.error(k, "required key is missing (3-D pre-cracks are parallelograms or disks with centre, normal, radius)");
        if (origin && ea && eb) {
          crack.origin = *origin;
          crack.edge_a = *ea;
          crack.edge_b = *eb;
        }
      }
      p.finish();
      f.precracks.push_back(crack);
    }
    r.finish();
  }

  void read_time() {
    if (!root_.has("time")) {
      root_.mark_known("time");
      root_.error("time", "required section is missing ({end: T})");
      return;
    }
    NodeReader r = root_.child("time");
    c_.time.end = r.required_number("end");
    r.require_positive("end", c_.time.end);
    r.mark_known("step");
    if (r.has("step") && !(r.raw("step").IsScalar() && r.raw("step").Scalar() == "auto")) {
      auto step = r.maybe_number("step");
      if (step && r.require_positive("step", *step)) c_.time.step = *step;
    } else if (!r.has("step")) {
      r.node()["step"] = "auto";
    }
    c_.time.safety = r.number("safety", 0.8);
    r.require_range("safety", c_.time.safety, 1e-6, 1.0);
    c_.time.override_stable_limit = r.boolean("override_stable_limit", false);
    c_.time.stop_at_breakage = r.boolean("stop_at_breakage", false);
    if (c_.time.stop_at_breakage && !c_.fracture.enabled)
      r.error("stop_at_breakage", "stopping at the first breakage needs bonds that break: the 'fracture' section");
    read_quasi_static(r);
    r.finish();
  }

  // time.quasi_static: {mass_scaling: auto | factor >= 1, damping: auto | 1/s >= 0}.
  void read_quasi_static(NodeReader& time) {
    time.mark_known("quasi_static");
    if (!time.has("quasi_static")) return;
    NodeReader r = time.child("quasi_static");
    c_.time.quasi_static = true;
    if (!c_.time.step) time.error("step", "quasi_static needs a given time.step (the coupling step the masses are scaled to)");
    auto number_or_auto = [&](const std::string& key, double automatic, double minimum) {
      r.mark_known(key);
      if (!r.has(key)) {
        r.node()[key] = "auto";
        return automatic;
      }
      if (r.raw(key).IsScalar() && r.raw(key).Scalar() == "auto") return automatic;
      auto v = r.maybe_number(key);
      if (!v) return automatic;
      if (*v < minimum) r.error(key, fmt::format("must be 'auto' or at least {}", minimum));
      return *v;
    };
    c_.time.mass_scaling = number_or_auto("mass_scaling", 0.0, 1.0);
    c_.time.damping = number_or_auto("damping", -1.0, 0.0);
    r.finish();
  }

  void read_output() {
    NodeReader r = root_.child("output");
    OutputSpec& o = c_.output;
    o.every = r.integer("every", 0);
    r.require_non_negative("every", static_cast<double>(o.every));
    if (auto times = r.maybe_numbers("times")) o.times = *times;
    if (o.every == 0 && o.times.empty()) {
      o.every = 100;
      r.node()["every"] = 100;
    }
    o.fields = r.strings("fields", {"displacement", "velocity", "micro_rotation", "stress", "strain_energy_density"});
    for (const auto& f : o.fields) check_output_field(r, f);
    o.series_every = r.integer("series_every", 10);
    r.require_positive("series_every", static_cast<double>(o.series_every));
    read_probes(r);
    NodeReader k = r.child("checkpoint");
    o.checkpoint.every = k.integer("every", 0);
    k.require_non_negative("every", static_cast<double>(o.checkpoint.every));
    o.checkpoint.minutes = k.number("minutes", 30.0);
    k.require_non_negative("minutes", o.checkpoint.minutes);
    k.finish();
    if (r.has("plot")) {
      NodeReader p = r.child("plot");
      o.plot.field = p.string("field", "displacement");
      o.plot.component = p.string("component", "magnitude");
      o.plot.magnification = p.number("magnification", 1.0);
      p.require_non_negative("magnification", o.plot.magnification);
      p.finish();
    } else {
      r.mark_known("plot");
    }
    r.finish();
  }

  // The history variables the case's material model keeps; -1 where the model cannot be made (its
  // errors are the material section's).
  int model_history_count() const {
    try {
      return make_solid_model<2>(c_.material)->history_count();
    } catch (const std::exception&) {
      return -1;
    }
  }

  // A field of the registry (io/output_fields.hpp) that this run has.
  void check_output_field(NodeReader& r, const std::string& name) {
    const OutputFieldInfo* field = find_output_field(name);
    if (!field) {
      std::string known;
      for (const auto& f : output_fields()) known += (known.empty() ? "" : ", ") + f.name;
      r.error("fields", fmt::format("unknown field '{}' (the fields: {})", name, known));
      return;
    }
    if (field->owner == FieldOwner::history) {
      if (model_history_count() == 0)
        r.error("fields", fmt::format("the field '{}' is the material model's history variables, and '{}' keeps none", name,
                                      c_.material.model));
      return;
    }
    const bool present = field->owner == FieldOwner::skeleton || (field->owner == FieldOwner::fracture && c_.fracture.enabled) ||
                         (field->owner == FieldOwner::pore_water && c_.fluid.enabled);
    if (!present)
      r.error("fields", fmt::format("the field '{}' needs a `{}` section, which this case does not have", name,
                                    owner_section(field->owner)));
  }

  void read_probes(NodeReader& output) {
    output.mark_known("probes");
    if (!output.has("probes")) return;
    if (!output.is_map("probes")) {
      output.error("probes", "expected a map of name -> position");
      return;
    }
    NodeReader r = output.child("probes");
    for (const auto& entry : r.node()) {
      const std::string name = entry.first.Scalar();
      // series.csv names a probe's columns p_NAME, pf_NAME: they must not be the crack pressures'.
      if (name == "tips" || name == "crack_path" || name == "far_field") {
        r.error(name, "probe name '" + name + "' is taken by the series column p_" + name + " (choose another name)");
        r.mark_known(name);
        continue;
      }
      if (auto x = read_vector(r, name)) c_.output.probes.push_back({name, *x});
    }
    r.finish();
  }

  // The pore water (formulation.md §3, §5, §8): present = the coupled model.
  void read_fluid() {
    root_.mark_known("fluid");
    if (!root_.has("fluid")) return;
    NodeReader r = root_.child("fluid");
    FluidSpec& f = c_.fluid;
    f.enabled = true;
    NodeReader w = r.child("water");
    f.water.density = w.number("density", 1000.0);
    w.require_positive("density", f.water.density);
    f.water.viscosity = w.number("viscosity", 1.0e-3);
    w.require_positive("viscosity", f.water.viscosity);
    f.water.bulk_modulus = w.number("bulk_modulus", 2.2e9);
    w.require_positive("bulk_modulus", f.water.bulk_modulus);
    f.water.surface_tension = w.number("surface_tension", 0.0728);
    w.require_positive("surface_tension", f.water.surface_tension);
    w.finish();
    f.bulk_water = r.boolean("bulk_water", true);
    auto k = r.maybe_number("permeability");
    auto kh = r.maybe_number("hydraulic_conductivity");
    if (!f.bulk_water) {
      // A dry skeleton: no bulk flow, so no permeability to give (a silently unused key misleads).
      for (const char* key : {"permeability", "hydraulic_conductivity"})
        if (r.has(key)) r.error(key, "the bulk holds no pore water (bulk_water: false): it has no permeability; remove the key");
    } else if (k.has_value() == kh.has_value()) {
      if (!r.has("permeability") && !r.has("hydraulic_conductivity"))
        r.error("permeability", "give permeability (intrinsic, m^2) or hydraulic_conductivity (m/s)");
      else if (k && kh)
        r.error("hydraulic_conductivity", "give either permeability (m^2) or hydraulic_conductivity (m/s), not both");
    } else if (k) {
      if (r.require_positive("permeability", *k)) f.permeability = {PermeabilitySpec::Kind::intrinsic, *k};
    } else if (r.require_positive("hydraulic_conductivity", *kh)) {
      f.permeability = {PermeabilitySpec::Kind::conductivity, *kh};
    }
    read_retention(r, f.retention);
    f.stabilization = r.number("stabilization", c_.material.stabilization);
    r.require_non_negative("stabilization", f.stabilization);
    f.residual_aperture = r.number("residual_aperture", 1e-6);
    r.require_positive("residual_aperture", f.residual_aperture);
    f.cavitation_pressure = r.number("cavitation_pressure", -1.0e5);
    if (!(f.cavitation_pressure < 0.0))
      r.error("cavitation_pressure", "give a pressure below zero (Pa; the water of a saturated crack cavitates below it)");
    const std::string order = r.string("order", "solid_first");
    if (order != "solid_first" && order != "fluid_first")
      r.error("order", fmt::format("unknown order '{}' (solid_first or fluid_first)", order));
    c_.fluid_numerics.fluid_first = order == "fluid_first";
    const std::string fracture_flow = r.string("fracture_flow", "implicit");
    if (fracture_flow != "implicit" && fracture_flow != "explicit")
      r.error("fracture_flow", fmt::format("unknown fracture_flow '{}' (implicit or explicit)", fracture_flow));
    c_.fluid_numerics.fracture_implicit = fracture_flow == "implicit";
    const std::string bulk_flow = r.string("bulk_flow", "explicit");
    if (bulk_flow != "implicit" && bulk_flow != "explicit")
      r.error("bulk_flow", fmt::format("unknown bulk_flow '{}' (explicit or implicit)", bulk_flow));
    c_.fluid_numerics.bulk_implicit = bulk_flow == "implicit";
    // auto: LU in 2-D; in 3-D its fill grows too fast (docs/performance.md), BiCGSTAB. Never PETSc:
    // over processes its last bits follow the split, the others' do not.
    const bool solver_given = r.has("bulk_solver");  // before r.string writes the default
    const std::string bulk_solver = r.string("bulk_solver", "auto");
    using Solver = FluidNumerics::BulkSolver;
    if (bulk_solver != "auto" && bulk_solver != "direct" && bulk_solver != "iterative" && bulk_solver != "petsc")
      r.error("bulk_solver", fmt::format("unknown bulk_solver '{}' (auto, direct, iterative or petsc)", bulk_solver));
    else if (solver_given && bulk_solver != "auto" && !c_.fluid_numerics.bulk_implicit)
      r.error("bulk_solver", "a solver of the implicit bulk step: needs bulk_flow: implicit");
    else if (bulk_solver == "petsc" && !DistributedSolve::available())
      r.error("bulk_solver", "petsc: " + DistributedSolve::unavailable_reason());
    c_.fluid_numerics.bulk_solver = bulk_solver == "petsc"                                                ? Solver::petsc
                                    : bulk_solver == "iterative" || (bulk_solver == "auto" && dim() == 3) ? Solver::iterative
                                                                                                          : Solver::direct;
    c_.fluid_numerics.safety = r.number("safety", 0.5);
    r.require_range("safety", c_.fluid_numerics.safety, 1e-6, 1.0);
    read_crack_compliance(r, f);
    read_injection(r);
    r.mark_known("crack_pressure");
    if (r.has("crack_pressure")) c_.crack_pressure = read_time_function(r, "crack_pressure");
    r.finish();
    if (!(c_.material.porosity > 0.0))
      root_.child("material").error("porosity", "the pore water needs a porosity > 0 (its storage is phi dS/dp + phi S/K_w)");
  }

  // fluid.crack_compliance: off (the sequential split), auto (factor 1) or a factor > 0 on the
  // estimated compliance of the crack (docs/hydraulic-fracture.md); needs the implicit fracture flow.
  void read_crack_compliance(NodeReader& r, FluidSpec& f) {
    if (!r.has("crack_compliance")) return;
    const YAML::Node node = r.node()["crack_compliance"];
    const std::string word = node.IsScalar() ? node.as<std::string>() : std::string();
    if (word == "off") {
      f.crack_compliance = 0.0;
    } else if (word == "auto") {
      f.crack_compliance = 1.0;
    } else {
      char* end = nullptr;
      const double factor = word.empty() ? 0.0 : std::strtod(word.c_str(), &end);
      if (word.empty() || *end != '\0' || !(factor > 0.0) || !std::isfinite(factor))
        r.error("crack_compliance",
                fmt::format("got '{}': give off, auto or a factor > 0 on the estimated crack compliance", word));
      else
        f.crack_compliance = factor;
    }
    r.mark_known("crack_compliance");
    if (f.crack_compliance > 0.0 && !c_.fluid_numerics.fracture_implicit)
      r.error("crack_compliance", "the crack-compliance coupling needs fracture_flow: implicit");
  }

  // fluid.injection: {at, rate, radius}; the points it feeds are found at t = 0 (PoreFluid::start).
  void read_injection(NodeReader& fluid) {
    fluid.mark_known("injection");
    if (!fluid.has("injection")) return;
    NodeReader r = fluid.child("injection");
    InjectionSpec inj;
    if (!r.has("at")) r.error("at", "required key is missing (the injection point)");
    if (auto x = read_vector(r, "at")) {
      inj.at = *x;
      if (!c_.box.contains(inj.at.data(), dim(), 1e-9)) r.error("at", "the injection point lies outside domain.box");
    }
    if (!r.has("rate"))
      r.error("rate", "required key is missing (m^2/s per unit thickness in 2-D, m^3/s in 3-D)");
    else
      inj.rate = read_time_function(r, "rate");
    inj.radius = positive_length(r, "radius", c_.horizon);
    r.finish();
    c_.injection = std::move(inj);
  }

  void read_retention(NodeReader& fluid, RetentionSpec& ret) {
    NodeReader r = fluid.child("retention");
    const std::string model = r.string("model", "van_genuchten");
    if (model == "saturated") {
      ret.model = RetentionSpec::Model::saturated;
      r.finish();
      return;
    }
    if (model != "van_genuchten") {
      r.error("model", fmt::format("unknown retention model '{}' (van_genuchten or saturated)", model));
      r.finish();
      return;
    }
    ret.air_entry_pressure = r.required_number("air_entry_pressure");
    r.require_positive("air_entry_pressure", ret.air_entry_pressure);
    ret.n = r.required_number("n");
    if (r.require_range("n", ret.n, 1.0, 1e9, true) && ret.n > 1.0)
      ret.m = r.number("m", 1.0 - 1.0 / ret.n);
    else
      ret.m = r.number("m", 0.5);
    r.require_range("m", ret.m, 1e-9, 1.0);
    if (ret.n <= 1.0) r.error("n", "van Genuchten n must exceed 1");
    r.finish();
  }

  // Incompressible water needs S_r < 1 at every initial pressure (formulation.md §5).
  void check_fluid_keys() {
    if (c_.injection && !c_.fracture.enabled)
      root_.child("fluid").error(
          "injection",
          "injection feeds fracture spaces: it needs the 'fracture' section (and a pre-crack at the injection point)");
    if (c_.injection && !c_.time.quasi_static)
      root_.child("fluid").error("injection",
                                 "a fluid-driven crack needs the quasi-static solid (time.quasi_static, with a given "
                                 "time.step): with the dynamic skeleton a pressurised crack gains energy the injection "
                                 "never put in and the run goes unstable (docs/hydraulic-fracture.md)");
    check_crack_pressure_keys();
    check_dry_bulk_keys();
    if (!c_.fluid.enabled || !std::isinf(c_.fluid.water.bulk_modulus)) return;
    bool saturated = c_.fluid.retention.saturated();
    for (const auto& init : c_.initial)
      if ((init.pressure && *init.pressure >= 0.0) || (init.fracture_pressure && *init.fracture_pressure >= 0.0))
        saturated = true;
    if (saturated)
      root_.child("fluid").child("water").error(
          "bulk_modulus", "incompressible water (inf) leaves a saturated point without storage: give a finite bulk modulus");
  }

  // fluid.crack_pressure holds the fracture spaces' pressure: no flow to inject into or to couple.
  void check_crack_pressure_keys() {
    if (!c_.crack_pressure) return;
    NodeReader f = root_.child("fluid");
    if (!c_.fracture.enabled)
      f.error("crack_pressure", "a prescribed crack pressure acts in fracture spaces: it needs the 'fracture' section");
    if (c_.injection)
      f.error("crack_pressure", "give either injection (the fracture flow) or crack_pressure (prescribed, no flow), not both");
    if (c_.fluid.crack_compliance > 0.0)
      f.error("crack_pressure", "a prescribed crack pressure has no fracture flow to couple: remove crack_compliance");
  }

  // bulk_water: false leaves nothing for a bulk pressure to act on.
  void check_dry_bulk_keys() {
    if (!c_.fluid.enabled || c_.fluid.bulk_water) return;
    NodeReader f = root_.child("fluid");
    if (c_.fluid_numerics.bulk_implicit)
      f.error("bulk_flow", "the bulk holds no pore water (bulk_water: false): no bulk flow to solve");
    for (const auto& init : c_.initial)
      if (init.pressure)
        f.error("bulk_water", "an initial pore pressure needs pore water in the bulk (bulk_water: true); use fracture_pressure");
    for (const auto& b : c_.boundaries)
      if (b.flux) f.error("bulk_water", fmt::format("face '{}': a water flux needs pore water in the bulk", b.face.name));
  }

  std::string file_;
  CaseDiagnostics diag_;
  NodeReader root_;
  Case c_;
  bool dim_ok_ = false;
  bool domain_ok_ = false;
};

Case read_yaml(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw CaseError(name, {{"(syntax)", e.mark.line + 1, "malformed YAML: " + e.msg}});
  }
  if (!root.IsMap()) throw CaseError(name, {{"(document)", 1, "a case file must be a map of keys"}});
  try {
    return CaseReader(root, name).read();
  } catch (const YAML::Exception& e) {  // a shape the reader does not expect: still a case error, with its line
    throw CaseError(name, {{"(document)", e.mark.line + 1, "the case's structure could not be read: " + e.msg}});
  }
}

}  // namespace

Case read_case_text(const std::string& text, const std::string& name) { return read_yaml(text, name); }

Case read_case_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("cannot open case file '{}'", path));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return read_yaml(buffer.str(), path);
}

}  // namespace muppm
