#include "muppm/io/snapshot.hpp"

#include <limits>

namespace muppm {

namespace {

template <int Dim, class Get>
PointArray vector3(const std::string& name, Index n, Get&& get) {
  PointArray a{name, 3, std::vector<double>(3 * static_cast<std::size_t>(n), 0.0)};
  for (Index i = 0; i < n; ++i) {
    const Vec<Dim> v = get(i);
    for (int c = 0; c < Dim; ++c) a.values[3 * i + c] = v[c];
  }
  return a;
}

// A rotation-like quantity: a scalar (about z) in 2-D, a 3-vector in 3-D.
template <int Dim, class Get>
PointArray rotation(const std::string& name, Index n, Get&& get) {
  constexpr int r = DimTraits<Dim>::rot;
  PointArray a{name, r, std::vector<double>(r * static_cast<std::size_t>(n), 0.0)};
  for (Index i = 0; i < n; ++i) {
    const Rot<Dim> v = get(i);
    for (int c = 0; c < r; ++c) a.values[r * i + c] = v[c];
  }
  return a;
}

// A full 3x3 tensor, row-major; in 2-D the zz entry comes from `zz(i)` and the rest are zero.
template <int Dim, class Get, class GetZZ>
PointArray tensor9(const std::string& name, Index n, Get&& get, GetZZ&& zz) {
  PointArray a{name, 9, std::vector<double>(9 * static_cast<std::size_t>(n), 0.0)};
  for (Index i = 0; i < n; ++i) {
    const Mat<Dim> t = get(i);
    for (int r = 0; r < Dim; ++r)
      for (int c = 0; c < Dim; ++c) a.values[9 * i + 3 * r + c] = t(r, c);
    if (Dim == 2) a.values[9 * i + 8] = zz(i);
  }
  return a;
}

}  // namespace

template <int Dim>
std::string snapshot_vtu(const PointCloud<Dim>& cloud, const SolidState<Dim>& s, const SolidModel<Dim>& model,
                         const std::vector<std::string>& fields, const FluidState<Dim>* fluid) {
  const Index n = cloud.size();
  std::vector<double> positions(3 * static_cast<std::size_t>(n), 0.0);
  for (Index i = 0; i < n; ++i)
    for (int c = 0; c < Dim; ++c) positions[3 * i + c] = cloud.position[i][c];

  std::vector<PointArray> arrays;
  std::vector<PointIntArray> ints;
  PointIntArray ids{"point_id", std::vector<int>(n)};
  for (Index i = 0; i < n; ++i) ids.values[i] = i;
  ints.push_back(std::move(ids));
  auto no_zz = [](Index) { return 0.0; };

  for (const auto& f : fields) {
    if (f == "displacement")
      arrays.push_back(vector3<Dim>(f, n, [&](Index i) { return s.displacement[i]; }));
    else if (f == "velocity")
      arrays.push_back(vector3<Dim>(f, n, [&](Index i) { return s.velocity[i]; }));
    else if (f == "micro_rotation")
      arrays.push_back(rotation<Dim>(f, n, [&](Index i) { return s.micro_rotation[i]; }));
    else if (f == "angular_velocity")
      arrays.push_back(rotation<Dim>(f, n, [&](Index i) { return s.angular_velocity[i]; }));
    else if (f == "stress")
      arrays.push_back(tensor9<Dim>(
          f, n, [&](Index i) { return s.stress[i]; },
          [&](Index i) { return s.shape_ok[i] ? model.out_of_plane_stress(s.strain[i], s.initial_stress_zz[i]) : 0.0; }));
    else if (f == "strain")
      arrays.push_back(tensor9<Dim>(
          f, n, [&](Index i) { return s.strain[i]; }, no_zz));
    else if (f == "couple_stress") {
      constexpr int r = DimTraits<Dim>::rot;
      PointArray a{f, r * Dim, std::vector<double>(static_cast<std::size_t>(r * Dim) * n)};
      for (Index i = 0; i < n; ++i)
        for (int p = 0; p < r; ++p)
          for (int q = 0; q < Dim; ++q) a.values[(r * Dim) * i + Dim * p + q] = s.couple_stress[i](p, q);
      arrays.push_back(std::move(a));
    } else if (f == "strain_energy_density")
      arrays.push_back(PointArray{f, 1, std::vector<double>(s.energy_density)});
    else if (f == "volume")
      arrays.push_back(PointArray{f, 1, std::vector<double>(cloud.volume)});
    else if (f == "boundary_layer")
      ints.push_back(PointIntArray{f, cloud.layer});
    else if (f == "damage")
      arrays.push_back(PointArray{f, 1, std::vector<double>(s.damage)});
    else if (f == "crack_width")
      arrays.push_back(PointArray{f, 1, std::vector<double>(s.crack_width)});
    else if (f == "bond_work_ratio")
      arrays.push_back(PointArray{f, 1, std::vector<double>(s.work_ratio)});
    else if (fluid && f == "pore_pressure")
      arrays.push_back(PointArray{f, 1, std::vector<double>(fluid->pressure)});
    else if (fluid && f == "saturation")
      arrays.push_back(PointArray{f, 1, std::vector<double>(fluid->saturation)});
    else if (fluid && f == "fracture_pressure") {
      PointArray a{f, 1, std::vector<double>(n, std::numeric_limits<double>::quiet_NaN())};  // NaN: no fracture space
      for (Index i = 0; i < n; ++i)
        if (fluid->has_fracture[i]) a.values[i] = fluid->fracture_pressure[i];
      arrays.push_back(std::move(a));
    } else if (f == "fractured")
      ints.push_back(PointIntArray{f, std::vector<int>(s.fractured.begin(), s.fractured.end())});
  }
  return vtu_document(positions, arrays, ints);
}

template std::string snapshot_vtu<2>(const PointCloud<2>&, const SolidState<2>&, const SolidModel<2>&,
                                     const std::vector<std::string>&, const FluidState<2>*);
template std::string snapshot_vtu<3>(const PointCloud<3>&, const SolidState<3>&, const SolidModel<3>&,
                                     const std::vector<std::string>&, const FluidState<3>*);

}  // namespace muppm
