// Scores controllers on an experiment's shared test references and prints
// the paper's table (mean and std of the episodic reward).
#include <cstdio>
#include <iostream>
#include <memory>

#include "ppo_tracking/atomic_file.hpp"
#include "ppo_tracking/command_line.hpp"
#include "ppo_tracking/evaluation.hpp"
#include "ppo_tracking/pi_controller.hpp"
#include "ppo_tracking/preview_oracle.hpp"

using namespace ppo_tracking;

int main(int argc, char** argv) {
  return runTool("evaluate", [&] {
    CommandLine cli("evaluate", "Scores PI and the preview oracle on the test references.");
    cli.option("experiment", "smooth", "experiment name or YAML path")
        .option("config-dir", defaultConfigDir(), "folder with plant.yaml and experiments/")
        .option("pi-gains", "", "PI gains YAML from fit_pi_gains (no PI row when empty)")
        .option("oracle-horizons", "1", "comma-separated preview horizons N of the oracle rows")
        .option("output", "", "JSON file for the table (default: results/<experiment>/evaluation.json)");
    if (!cli.parse(argc, argv)) return 0;

    const Experiment experiment = Experiment::load(cli.text("config-dir"), cli.text("experiment"));
    const std::vector<Reference> tests = experiment.testReferences();
    const DriveTrainParameters& plant = experiment.plant().drive_train;

    std::vector<std::unique_ptr<Controller>> controllers;
    if (!cli.text("pi-gains").empty())
      controllers.push_back(std::make_unique<PiController>(loadPiGains(cli.text("pi-gains")),
                                                           plant.input_torque, plant.time_step));
    for (const std::string& horizon : cli.list("oracle-horizons"))
      controllers.push_back(std::make_unique<PreviewOracle>(
          plant, experiment.config().lag, experiment.config().reward_beta,
          parseInteger(horizon, "--oracle-horizons")));

    std::vector<ResultRow> rows;
    for (auto& controller : controllers)
      rows.push_back({controller->name(), scoreController(experiment, *controller, tests), 1});

    std::cout << resultTableMarkdown(experiment.name(), rows);
    std::string output = cli.text("output");
    if (output.empty()) output = "results/" + experiment.name() + "/evaluation.json";
    writeFileAtomically(output, resultTableJson(experiment.name(), rows));
    std::printf("wrote %s\n", output.c_str());
    return 0;
  });
}
