// The pore water's state: per-point arrays (structure of arrays), aligned with the point cloud.
// Bulk pressure at every point; fracture pressure only where `has_fracture` (formulation.md §1).
#pragma once

#include <limits>

#include "muppm/core/types.hpp"

namespace muppm {

template <int Dim>
struct FluidState {
  using V = Vec<Dim>;
  using M = Mat<Dim>;

  // Degrees of freedom (Pa; compression positive, suction = -p).
  std::vector<double> pressure, fracture_pressure;
  std::vector<unsigned char> has_fracture;  // the point is fractured and carries p_f (sticky)

  // Constitutive values at the current pressures (§3, §5).
  std::vector<double> saturation, storage, mobility;                             // S_r, C, k_r k / mu_w
  std::vector<double> fracture_saturation, fracture_storage, fracture_mobility;  // S_rf, A (dS/dp + S/K_w), M_f
  std::vector<double> fracture_fraction;                                         // A_i: fracture volume per point volume, now
  std::vector<double> fracture_fraction_old;  // A_i at the last opening update (the opening storage)
  // With the crack-compliance coupling (fluid.crack_compliance): the water held in the fracture
  // space per point volume, a state of its own (the skeleton's opening lags it), and the
  // compliance dA/dp_f the implicit step stores water in.
  std::vector<double> fracture_content, fracture_compliance;

  // Kinematics: inverse fluid shape tensor over all bonds (constant), potential gradient (20) and
  // Darcy flux (24); the fracture band's normaliser (largest eigenvalue of its shape tensor).
  Array<M> shape_inv;
  std::vector<double> inverse_length_sum;  // sum_j V_j / |xi| over the family (stable step)
  Array<V> gradient, flux;
  std::vector<double> fracture_norm;

  // The solid's volumetric strain at the last fluid step and its rate over the coupling step.
  std::vector<double> volumetric_strain, volumetric_rate;
  std::vector<unsigned char> family_changed;  // lost bonds since the last fluid step

  // Rates of the explicit update (Pa/s) and the exchange Q_s (14), positive from bulk to fracture.
  std::vector<double> rate, fracture_rate, exchange;

  // Boundary layers: prescribed pressure (flag) and the flux source per unit volume (1/s).
  std::vector<unsigned char> prescribed;
  // A pressure face's: the face's value p_b (Pa) and, reflected, the body point whose pressure
  // the layer's reflects (p = 2 p_b - p_image; -1: p = p_b on the layer, formulation.md §7).
  std::vector<double> boundary_value;
  std::vector<Index> pressure_image;
  std::vector<unsigned> image_axes;  // the reflection's axis bit (a pressure_image's)
  // A reflected pressure face's S_r(p_b) p_b: what its layer's points (and their mirrors) push the
  // skeleton with (37), a load at the face's value (their reflected pressure serves the flow alone:
  // a pore force that followed the image's pressure without its volume change would make energy);
  // NaN elsewhere.
  std::vector<double> face_load;
  // The layer of an impermeable face: no pore water of its own (it mirrors the body's for the
  // flow) and no pore-pressure force on the skeleton.
  std::vector<unsigned char> dry;
  std::vector<double> source;
  std::vector<double> fracture_source;  // injection into the fracture space per unit volume (1/s)
  // At prescribed points, the water flowing in from the body per unit volume (1/s): summed
  // over the layers it is the outflow through the boundary.
  std::vector<double> boundary_inflow, fracture_boundary_inflow;  // bulk, fracture space
  std::vector<double> exchange_integral;                          // the exchange over the fracture sub-steps (per volume)

  // Every array, for checkpoint and restart (core/archive.hpp).
  template <class Archive>
  void checkpoint(Archive& ar) {
    ar("pressure", pressure), ar("fracture_pressure", fracture_pressure), ar("has_fracture", has_fracture);
    ar("saturation", saturation), ar("storage", storage), ar("mobility", mobility);
    ar("fracture_saturation", fracture_saturation), ar("fracture_storage", fracture_storage);
    ar("fracture_mobility", fracture_mobility), ar("fracture_fraction", fracture_fraction);
    ar("fracture_fraction_old", fracture_fraction_old), ar("fracture_content", fracture_content);
    ar("fracture_compliance", fracture_compliance), ar("shape_inv", shape_inv);
    ar("inverse_length_sum", inverse_length_sum), ar("gradient", gradient), ar("flux", flux);
    ar("fracture_norm", fracture_norm), ar("volumetric_strain", volumetric_strain);
    ar("volumetric_rate", volumetric_rate), ar("family_changed", family_changed), ar("rate", rate);
    ar("fracture_rate", fracture_rate), ar("exchange", exchange), ar("prescribed", prescribed);
    ar("boundary_value", boundary_value), ar("pressure_image", pressure_image), ar("image_axes", image_axes);
    ar("face_load", face_load), ar("dry", dry), ar("source", source), ar("fracture_source", fracture_source);
    ar("boundary_inflow", boundary_inflow), ar("fracture_boundary_inflow", fracture_boundary_inflow);
    ar("exchange_integral", exchange_integral);
  }

  void resize(Index n) {
    for (auto* a : {&pressure,
                    &fracture_pressure,
                    &saturation,
                    &storage,
                    &mobility,
                    &fracture_saturation,
                    &fracture_storage,
                    &fracture_mobility,
                    &fracture_fraction,
                    &fracture_fraction_old,
                    &fracture_content,
                    &fracture_compliance,
                    &inverse_length_sum,
                    &fracture_norm,
                    &volumetric_strain,
                    &volumetric_rate,
                    &rate,
                    &fracture_rate,
                    &exchange,
                    &source,
                    &fracture_source,
                    &boundary_inflow,
                    &fracture_boundary_inflow,
                    &exchange_integral,
                    &boundary_value})
      a->assign(n, 0.0);
    has_fracture.assign(n, 0);
    family_changed.assign(n, 0);
    prescribed.assign(n, 0);
    pressure_image.assign(n, -1);
    image_axes.assign(n, 0u);
    dry.assign(n, 0);
    face_load.assign(n, std::numeric_limits<double>::quiet_NaN());
    shape_inv.assign(n, M::Zero());
    gradient.assign(n, V::Zero());
    flux.assign(n, V::Zero());
  }
};

}  // namespace muppm
