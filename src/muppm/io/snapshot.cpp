#include "muppm/io/snapshot.hpp"

#include <algorithm>
#include <limits>

#include "muppm/core/error.hpp"
#include "muppm/io/output_fields.hpp"

namespace muppm {

namespace {

template <int Dim>
struct SnapshotSource {
  const PointCloud<Dim>& cloud;
  const SolidState<Dim>& s;
  const SolidModel<Dim>& model;
  const FluidState<Dim>* fluid;    // null in a dry run (no pore-water field is then registered for it)
  const std::vector<Index>* rows;  // the points written, ascending; null: all
  Index size() const { return rows ? static_cast<Index>(rows->size()) : cloud.size(); }
  Index point(Index k) const { return rows ? (*rows)[k] : k; }  // the point of row k
  // The rows' values of a per-point array of `width` values a point (as Out's).
  template <class T, class Out = T>
  std::vector<Out> pick(const std::vector<T>& values, std::size_t width = 1) const {
    std::vector<Out> picked(static_cast<std::size_t>(size()) * width);
    for (Index k = 0; k < size(); ++k)
      std::copy_n(values.begin() + static_cast<std::ptrdiff_t>(point(k) * width), width,
                  picked.begin() + static_cast<std::ptrdiff_t>(k * width));
    return picked;
  }
};

// A vector as 3 components (z = 0 in 2-D).
template <int Dim, class Get>
PointArray vector3(const std::string& name, const SnapshotSource<Dim>& x, Get&& get) {
  const Index n = x.size();
  PointArray a{name, 3, std::vector<double>(3 * static_cast<std::size_t>(n), 0.0)};
  for (Index i = 0; i < n; ++i) {
    const Vec<Dim> v = get(x.point(i));
    for (int c = 0; c < Dim; ++c) a.values[3 * i + c] = v[c];
  }
  return a;
}

// A rotation-like quantity: a scalar (about z) in 2-D, a 3-vector in 3-D.
template <int Dim, class Get>
PointArray rotation(const std::string& name, const SnapshotSource<Dim>& x, Get&& get) {
  constexpr int r = DimTraits<Dim>::rot;
  const Index n = x.size();
  PointArray a{name, r, std::vector<double>(r * static_cast<std::size_t>(n), 0.0)};
  for (Index i = 0; i < n; ++i) {
    const Rot<Dim> v = get(x.point(i));
    for (int c = 0; c < r; ++c) a.values[r * i + c] = v[c];
  }
  return a;
}

// A full 3x3 tensor, row-major; in 2-D the zz entry comes from `zz(i)` and the rest are zero.
template <int Dim, class Get, class GetZZ>
PointArray tensor9(const std::string& name, const SnapshotSource<Dim>& x, Get&& get, GetZZ&& zz) {
  const Index n = x.size();
  PointArray a{name, 9, std::vector<double>(9 * static_cast<std::size_t>(n), 0.0)};
  for (Index i = 0; i < n; ++i) {
    const Mat<Dim> t = get(x.point(i));
    for (int r = 0; r < Dim; ++r)
      for (int c = 0; c < Dim; ++c) a.values[9 * i + 3 * r + c] = t(r, c);
    if (Dim == 2) a.values[9 * i + 8] = zz(x.point(i));
  }
  return a;
}

template <int Dim>
PointArray couple_stress(const std::string& name, const SnapshotSource<Dim>& x) {
  constexpr int r = DimTraits<Dim>::rot;
  const Index n = x.size();
  PointArray a{name, r * Dim, std::vector<double>(static_cast<std::size_t>(r * Dim) * n)};
  for (Index i = 0; i < n; ++i)
    for (int p = 0; p < r; ++p)
      for (int q = 0; q < Dim; ++q) a.values[(r * Dim) * i + Dim * p + q] = x.s.couple_stress[x.point(i)](p, q);
  return a;
}

template <int Dim>
PointArray fracture_pressure(const std::string& name, const SnapshotSource<Dim>& x) {
  const FluidState<Dim>& f = *x.fluid;
  const Index n = x.size();
  PointArray a{name, 1, std::vector<double>(n, std::numeric_limits<double>::quiet_NaN())};  // NaN: no fracture space
  for (Index i = 0; i < n; ++i)
    if (f.has_fracture[x.point(i)]) a.values[i] = f.fracture_pressure[x.point(i)];
  return a;
}

template <int Dim>
using FieldWriter = void (*)(const std::string& name, const SnapshotSource<Dim>&, PointData&);

template <int Dim>
struct FieldEntry {
  OutputFieldInfo info;
  FieldWriter<Dim> write;
};

constexpr int rot2 = DimTraits<2>::rot, rot3 = DimTraits<3>::rot;

// The registry: one entry per field, in the order docs/case-format.md lists them.
template <int Dim>
const std::vector<FieldEntry<Dim>>& field_registry() {
  using Src = SnapshotSource<Dim>;
  using Out = PointData;
  using O = FieldOwner;
  static const std::vector<FieldEntry<Dim>> registry = {
      {{"displacement", O::skeleton, 3, 3},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back(vector3<Dim>(f, x, [&](Index i) { return x.s.displacement[i]; }));
       }},
      {{"velocity", O::skeleton, 3, 3},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back(vector3<Dim>(f, x, [&](Index i) { return x.s.velocity[i]; }));
       }},
      {{"micro_rotation", O::skeleton, rot2, rot3},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back(rotation<Dim>(f, x, [&](Index i) { return x.s.micro_rotation[i]; }));
       }},
      {{"angular_velocity", O::skeleton, rot2, rot3},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back(rotation<Dim>(f, x, [&](Index i) { return x.s.angular_velocity[i]; }));
       }},
      {{"stress", O::skeleton, 9, 9},
       [](const std::string& f, const Src& x, Out& o) {
         const auto& s = x.s;
         o.reals.push_back(tensor9<Dim>(
             f, x, [&](Index i) { return s.stress[i]; },
             [&](Index i) { return s.shape_ok[i] ? x.model.out_of_plane_stress(s.strain[i], s.initial_stress_zz[i]) : 0.0; }));
       }},
      {{"strain", O::skeleton, 9, 9},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back(tensor9<Dim>(
             f, x, [&](Index i) { return x.s.strain[i]; }, [](Index) { return 0.0; }));
       }},
      {{"couple_stress", O::skeleton, rot2 * 2, rot3 * 3},
       [](const std::string& f, const Src& x, Out& o) { o.reals.push_back(couple_stress(f, x)); }},
      {{"strain_energy_density", O::skeleton, 1, 1},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back({f, 1, x.pick(x.s.energy_density)});
       }},
      {{"volume", O::skeleton, 1, 1},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back({f, 1, x.pick(x.cloud.volume)});
       }},
      {{"boundary_layer", O::skeleton, 1, 1},
       [](const std::string& f, const Src& x, Out& o) {
         o.ints.push_back({f, x.pick(x.cloud.layer)});
       }},
      {{"damage", O::fracture, 1, 1},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back({f, 1, x.pick(x.s.damage)});
       }},
      {{"fractured", O::fracture, 1, 1},
       [](const std::string& f, const Src& x, Out& o) {
         o.ints.push_back({f, x.template pick<unsigned char, int>(x.s.fractured)});
       }},
      {{"crack_width", O::fracture, 1, 1},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back({f, 1, x.pick(x.s.crack_width)});
       }},
      {{"bond_work_ratio", O::fracture, 1, 1},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back({f, 1, x.pick(x.s.work_ratio)});
       }},
      {{"pore_pressure", O::pore_water, 1, 1},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back({f, 1, x.pick(x.fluid->pressure)});
       }},
      {{"fracture_pressure", O::pore_water, 1, 1},
       [](const std::string& f, const Src& x, Out& o) { o.reals.push_back(fracture_pressure(f, x)); }},
      {{"history", O::history, 0, 0},  // point-major: the law's variables, in its order
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back({f, x.s.history_count, x.pick(x.s.history, static_cast<std::size_t>(x.s.history_count))});
       }},
      {{"saturation", O::pore_water, 1, 1},
       [](const std::string& f, const Src& x, Out& o) {
         o.reals.push_back({f, 1, x.pick(x.fluid->saturation)});
       }},
  };
  return registry;
}

}  // namespace

const std::vector<OutputFieldInfo>& output_fields() {
  static const std::vector<OutputFieldInfo> infos = [] {
    std::vector<OutputFieldInfo> v;
    for (const auto& e : field_registry<2>()) v.push_back(e.info);
    return v;
  }();
  return infos;
}

const OutputFieldInfo* find_output_field(const std::string& name) {
  for (const auto& f : output_fields())
    if (f.name == name) return &f;
  return nullptr;
}

const char* owner_section(FieldOwner owner) {
  switch (owner) {
    case FieldOwner::fracture:
      return "fracture";
    case FieldOwner::pore_water:
      return "fluid";
    case FieldOwner::history:
      return "material.model";
    case FieldOwner::skeleton:
      break;
  }
  return "";
}

template <int Dim>
PointData snapshot_points(const PointCloud<Dim>& cloud, const SolidState<Dim>& s, const SolidModel<Dim>& model,
                          const std::vector<std::string>& fields, const FluidState<Dim>* fluid,
                          const std::vector<Index>* points) {
  const SnapshotSource<Dim> source{cloud, s, model, fluid, points};
  const Index n = source.size();
  PointData out;
  out.positions.assign(3 * static_cast<std::size_t>(n), 0.0);
  for (Index i = 0; i < n; ++i)
    for (int c = 0; c < Dim; ++c) out.positions[3 * i + c] = cloud.position[source.point(i)][c];
  PointIntArray ids{"point_id", std::vector<int>(n)};
  for (Index i = 0; i < n; ++i) ids.values[i] = source.point(i);
  out.ints.push_back(std::move(ids));
  for (const auto& name : fields)
    for (const auto& entry : field_registry<Dim>())
      if (entry.info.name == name) {
        if (entry.info.owner == FieldOwner::pore_water && !fluid)
          throw Error("the field '" + name + "' needs `fluid` (the case reader refuses it in a dry case)");
        entry.write(name, source, out);
      }
  return out;
}

template PointData snapshot_points<2>(const PointCloud<2>&, const SolidState<2>&, const SolidModel<2>&,
                                      const std::vector<std::string>&, const FluidState<2>*, const std::vector<Index>*);
template PointData snapshot_points<3>(const PointCloud<3>&, const SolidState<3>&, const SolidModel<3>&,
                                      const std::vector<std::string>&, const FluidState<3>*, const std::vector<Index>*);

}  // namespace muppm
