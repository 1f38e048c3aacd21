// The "Ensemble: the spread over seeds" part of the report of a study's run (docs/method.md
// §26): for each study quantity, its mean, sample standard deviation, extremes and relative
// spread over the runs that differ only by the seed of the lattice perturbation, its verdict
// (reproducible below 10 %, else chaotic), and a sentence of each from those numbers: mean ± std
// when reproducible, the band min–max when chaotic. Numbers from study.json's "ensemble".
#pragma once

#include <filesystem>
#include <mstch/mstch.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace sphwall::report {

// The part's context, or `false` when the study has no ensemble. `source` is study.json
// relative to the report; `study` and `own_run` the folders of the study and of this run.
mstch::node ensemble_section(const nlohmann::json& manifest, const std::string& source,
                             const std::filesystem::path& study,
                             const std::filesystem::path& own_run);

// One quantity's sentence from its statistics (study.json ensemble.statistics.NAME), e.g.
// "Wall displacement 12.3 ± 0.4 mm over 5 seeds (3.2 %): reproducible."
// `runs`: the ensemble's completed runs; a quantity fewer of them have is said to be so.
std::string ensemble_sentence(const std::string& quantity, const nlohmann::json& statistics,
                              std::size_t runs = 0);

}  // namespace sphwall::report
