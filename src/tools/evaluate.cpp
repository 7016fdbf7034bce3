// Scores controllers on an experiment's shared test references and prints
// the paper's table (mean and std of the episodic reward). Policies trained
// on another experiment give the generalisation matrix; --robustness scores
// every controller on disturbed plants.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "ppo_tracking/control/controller_set.hpp"
#include "ppo_tracking/control/evaluation.hpp"
#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/plant/plant_disturbance.hpp"
#include "support/command_line.hpp"

using namespace ppo_tracking;

int main(int argc, char** argv) {
  return runTool("evaluate", [&] {
    CommandLine cli("evaluate",
                    "Scores PI, the preview oracle and saved PPO policies on the test references.");
    cli.option("experiment", "smooth", "experiment name or YAML path (its test references)")
        .option("config-dir", "",
                "folder with plant.yaml and experiments/ (default: the package's config)")
        .option("pi-gains", "",
                "comma-separated PI gains YAMLs from fit_pi_gains, one PI row each (none when "
                "empty)")
        .option("oracle-horizons", "1", "comma-separated preview horizons N of the oracle rows")
        .option(
            "policies", "",
            "comma-separated LABEL=WEIGHTS or WEIGHTS (label: its argument); one label pools runs")
        .option("robustness", "", "robustness study YAML: score every row on each scenario")
        .option("output", "",
                "JSON file for the table (default: results/<experiment>/evaluation.json)");
    if (!cli.parse(argc, argv)) return 0;

    const Experiment experiment = Experiment::load(cli.configDir(), cli.text("experiment"));
    const std::vector<Reference> tests = experiment.testReferences();

    std::vector<int> horizons;
    for (const std::string& horizon : cli.list("oracle-horizons"))
      horizons.push_back(parseInteger(horizon, "--oracle-horizons"));
    std::vector<NamedController> controllers =
        makeControllers(experiment, cli.list("pi-gains"), horizons, cli.list("policies"));

    std::vector<PlantDisturbance> scenarios{PlantDisturbance{}};
    std::uint64_t noise_seed = 0;
    if (!cli.text("robustness").empty()) {
      const RobustnessStudy study = loadRobustnessStudy(cli.text("robustness"));
      scenarios = study.scenarios;
      noise_seed = study.noise_seed;
    }

    std::vector<ResultRow> rows;
    for (const PlantDisturbance& scenario : scenarios) {
      for (NamedController& named : controllers) {
        TrackingEnvironment environment = experiment.makeEnvironment(scenario, noise_seed);
        const std::string label =
            scenarios.size() > 1 ? named.label + " @ " + scenario.name : named.label;
        const std::vector<double> rewards = scoreController(environment, *named.controller, tests);
        // Policies of several runs under one label pool into one row.
        auto row = std::find_if(rows.begin(), rows.end(),
                                [&](const ResultRow& r) { return r.label == label; });
        if (row == rows.end()) {
          rows.push_back({label, rewards, 1});
        } else {
          row->rewards.insert(row->rewards.end(), rewards.begin(), rewards.end());
          ++row->runs;
        }
      }
    }

    std::cout << resultTableMarkdown(experiment.name(), rows);
    std::string output = cli.text("output");
    if (output.empty()) output = "results/" + experiment.name() + "/evaluation.json";
    writeFileAtomically(output, resultTableJson(experiment.name(), rows));
    std::printf("wrote %s\n", output.c_str());
    return 0;
  });
}
