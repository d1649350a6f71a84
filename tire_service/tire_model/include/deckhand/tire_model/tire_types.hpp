// Tire operating point and tire output types shared by every tire model.
//
// Frame and sign conventions (the whole project uses them; see docs/conventions.md):
//   Wheel frame W at the contact-patch centre: x forward along the wheel heading,
//   y to the wheel's right, z down (right-handed, as the deck frame D and body frame B).
//   - kappa     = -Vsx / |Vcx| with Vsx = Vcx - Vr, Vr = re * Omega (positive when driving,
//                 -1 for a locked wheel rolling forward).
//   - alpha_rad : tan(alpha) = -Vcy / |Vcx|. A contact patch sliding to the left
//                 (Vcy < 0) has alpha > 0 and gets Fy > 0 (to the right).
//                 This alpha equals the TYDEX / Adams .tir slip angle.
//   - gamma_rad : camber, rotation about +x; positive = top of the wheel tilted to the
//                 wheel's right. Camber thrust acts toward the lean: Fy > 0 for gamma > 0.
//   - phi_per_m : spin (turn slip) phi = -omega_z / Vcx with omega_z = psi_dot_W - Omega sin(gamma),
//                 psi_dot_W the wheel's yaw rate about +z (down: clockwise seen from above).
//                 Turning about the patch clockwise while rolling forward gives phi < 0.
//   - Fx, Fy    : force of the ground on the tire, in W axes.
//   - Mz        : moment of the ground on the tire about +z at the contact centre
//                 (positive clockwise seen from above). The aligning torque of a tire with
//                 alpha > 0 is negative (it turns the wheel toward the direction of travel).
#pragma once

namespace deckhand::tire_model {

// Steady-state operating point (the slips are given, not derived).
struct SlipInputs {
  double kappa = 0.0;       // longitudinal slip, dimensionless
  double alpha_rad = 0.0;   // slip angle
  double gamma_rad = 0.0;   // camber angle
  double phi_per_m = 0.0;   // spin / turn slip
  double fz_N = 0.0;        // normal load, >= 0 (no tension)
  double mu = 0.0;          // road friction coefficient (the tire data's reference_mu reproduces the data as given)
  double vcx_mps = 1.0;     // forward speed of the contact centre; only its sign (rolling direction) and
                            // low-speed regularisation may use it
};

// Force and moment of the ground on the tire, wheel frame W, at the contact centre.
struct ForceMoment {
  double fx_N = 0.0;
  double fy_N = 0.0;
  double mz_Nm = 0.0;
};

// Contact kinematics of one wheel, wheel frame W: what the vehicle model gives a tire each step.
struct ContactKinematics {
  double vcx_mps = 0.0;            // contact-centre velocity over the ground, W x
  double vcy_mps = 0.0;            // contact-centre velocity over the ground, W y
  double spin_radps = 0.0;         // wheel spin Omega (positive rolling forward)
  double yaw_rate_radps = 0.0;     // psi_dot_W, wheel yaw rate about +z (down)
  double gamma_rad = 0.0;          // camber
  double gamma_rate_radps = 0.0;   // camber rate (for the camber transient's non-lagging part)
  double fz_N = 0.0;               // normal load
  double mu = 0.0;                 // road friction coefficient
};

// Slip-dependent characteristics of a steady-state model at one load and friction,
// used by transient models (stiffnesses at zero slip, peak values).
struct SlipCharacteristics {
  double cornering_stiffness_N_per_rad = 0.0;   // dFy/dalpha at alpha = 0
  double slip_stiffness_N = 0.0;                // dFx/dkappa at kappa = 0
  double camber_stiffness_N_per_rad = 0.0;      // dFy/dgamma at gamma = 0
  double peak_fy_N = 0.0;                       // max |Fy| over alpha (pure side slip)
  double peak_alpha_rad = 0.0;                  // slip angle of that peak (> 0)
  double peak_tan_alpha = 0.0;                  // tan(peak_alpha_rad) if the model has it without a tan (else 0)
  double peak_fx_N = 0.0;                       // max |Fx| over kappa (pure longitudinal slip)
  double peak_kappa = 0.0;                      // slip of that peak (> 0)
};

}  // namespace deckhand::tire_model
