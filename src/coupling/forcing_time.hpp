#pragma once
// The default relaxation time tau0 of the direct forcing (ib/direct_forcing.hpp,
// forcing_weight), in a header of its own so that the case file (io/config/case.hpp) can take
// it without the coupling's kernels.

namespace ibdem::coupling {

/// Default relaxation time tau0 of the forcing, s: the paper's fluid step (Schnorr Filho et al.
/// 2022, §3: dt = 1e-3 s), at which forcing_weight equals the plain volume-fraction form that the
/// ten Cate and settling-tube validations were run with (docs/validation.md); at any other step
/// it keeps that validated effective sphere. The one definition of the default: CouplingOptions,
/// the case file's coupling.forcing_time and the validation drivers take it from here.
inline constexpr double kDefaultForcingTime = 1.0e-3;

}  // namespace ibdem::coupling
