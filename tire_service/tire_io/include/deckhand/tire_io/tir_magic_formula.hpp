// .tir property file <-> MagicFormulaCoefficients (MF 6.1 names; MF 5.2 and 6.2 files are
// read too: keys a file lacks keep their neutral defaults, keys the struct lacks are ignored).
//
// Reading:
//  - [UNITS] must be SI: LENGTH 'meter', FORCE 'newton', ANGLE 'radians' (or 'radian'),
//    MASS 'kg', TIME 'second'. Any other unit is rejected with a TireFileError naming the
//    key (no conversion: convert the file to SI first).
//  - Each coefficient is taken from its usual section; if absent there, from any other section
//    (older files place some keys elsewhere).
//  - Required: FNOMIN > 0, UNLOADED_RADIUS > 0. TYRESIDE must be LEFT, RIGHT or SYMMETRIC.
//    With TirCompleteness::kForceModel (what load_tire_data asks for) also the keys the
//    force curves cannot do without (PCY1, PDY1, PKY1, PKY2, PCX1, PDX1, PKX1, QBZ1, QCZ1,
//    QDZ1): a truncated file is refused instead of giving zero or NaN forces.
//  - Numbers are plain decimals (no 'nan', 'inf', hex) within the plausible range of their
//    quantity (config/plausible.hpp: loads, sizes, masses, stiffnesses ... by key; every
//    other coefficient |c| <= 1e6). A 0 in a key whose neutral value is 0 means "not given".
//  - [DECKHAND] REFERENCE_MU (> 0): friction of the surface the data describe; 1.0 if absent.
//    Other [DECKHAND] keys carry data-sheet properties MF 6.1 has no key for (spin relaxation
//    length, low-speed damping, ply steer, ...); other programs ignore the section.
// Writing: every coefficient of the struct, grouped in the standard sections, with 17
// significant digits so that the file reads back to identical values.
#pragma once

#include <string>

#include "deckhand/tire_model/magic_formula_coefficients.hpp"

namespace deckhand::tire_io {

// How complete a file must be: kAsWritten takes what it has (neutral defaults for the
// rest); kForceModel also requires the force-curve keys listed above.
enum class TirCompleteness { kAsWritten, kForceModel };

// Throws TireFileError naming file, line and key.
tire_model::MagicFormulaCoefficients read_tir_magic_formula(const std::string& path,
                                                            TirCompleteness completeness = TirCompleteness::kAsWritten);

// Same, from text already in memory (`file_name` for error messages).
tire_model::MagicFormulaCoefficients parse_tir_magic_formula(const std::string& text, const std::string& file_name,
                                                             TirCompleteness completeness = TirCompleteness::kAsWritten);

// The .tir text for `coeffs`. `header_comment` (may span lines) is written as '$' comments
// at the top.
std::string format_tir_magic_formula(const tire_model::MagicFormulaCoefficients& coeffs,
                                     const std::string& header_comment);

// Writes format_tir_magic_formula(...) to `path`. Throws TireFileError if it cannot write.
void write_tir_magic_formula(const std::string& path, const tire_model::MagicFormulaCoefficients& coeffs,
                             const std::string& header_comment);

}  // namespace deckhand::tire_io
