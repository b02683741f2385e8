#pragma once
// The job's vibration (JobSpec::vibration, the schema row "excitation") as the comfort library's
// Excitation, and the ISO 2631-1 figures of one evaluated design under it. The FE evaluation gives the
// seat-to-head transfer function (modulus and unwrapped phase on its grid); the comfort library does the
// rest (docs/comfort.md).
#include <string>

#include "seatpan/app/job.hpp"
#include "seatpan/comfort/assess.hpp"
#include "seatpan/spine/evaluation.hpp"

namespace seatpan::app {

// The forms, for help texts and messages.
inline constexpr const char* kVibrationForms = "sine | psd:FILE.csv | time:FILE.csv | road:CLASS:KMH";

// The vibration as the comfort library's input. sine: the job's own sweep (rms_g over fmin_hz..fmax_hz);
// psd / time: the values carried, else the file read (its refusals keep their "FILE:LINE: reason");
// road: ISO 8608 class A-E at 0 < KMH <= 300 through the quarter car (comfort/road_profile.hpp). Throws
// std::invalid_argument "invalid field 'excitation' (...): why" for anything it cannot use.
comfort::Excitation comfort_excitation(const JobSpec& spec);

// The spec's vibration with a psd/time file read into its values (a DDS request carries them, and the
// result store's key is of the values, not of a path). Throws as comfort_excitation.
Vibration with_values(const JobSpec& spec);

// A canonical text of the vibration for the result store's key: the form's kind, the road's class and
// speed (%a), the sweep's nothing more (its band and amplitude are fields of their own), a psd's or a
// time history's values as their count and two 64-bit FNV-1a digests of their bytes. Reads a file.
std::string vibration_key(const JobSpec& spec);

// A comfort term is weighted: the evaluations then compute the comfort figures.
bool comfort_weighted(const JobSpec& spec);

// The seat-to-head transfer of an evaluation (its STHT modulus and unwrapped phase).
comfort::TransferFunction seat_to_head(const spine::EvaluationResult& r);

// The figures of one evaluated design: the default ComfortOptions (60 s realisations, seed 2631, 2048 Hz,
// ISO's 0.5-80 Hz band cut to the FE grid), a rigid seat (the seat surface is the seat base).
comfort::ComfortMetrics assess_comfort(const spine::EvaluationResult& r, const comfort::Excitation& input);

}  // namespace seatpan::app
