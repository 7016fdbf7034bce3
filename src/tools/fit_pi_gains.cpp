// Fits the PI gains of an experiment offline and writes them for the PI node.
#include <cstdio>
#include <iostream>

#include "ppo_tracking/control/pi_gain_fit.hpp"
#include "support/command_line.hpp"

using namespace ppo_tracking;

int main(int argc, char** argv) {
  return runTool("fit_pi_gains", [&] {
    CommandLine cli("fit_pi_gains",
                    "Grid search over (K_P, K_I), then Ceres LBFGS, minimising the mean cost over "
                    "the experiment's training references.");
    cli.option("experiment", "smooth", "experiment name or YAML path")
        .option("config-dir", "",
                "folder with plant.yaml, pi_fit.yaml, experiments/ (default: the package's config)")
        .option("output", "", "gains YAML to write (default: results/pi_gains/<experiment>.yaml)")
        .flag("quiet", "print the result only, not Ceres' full report");
    if (!cli.parse(argc, argv)) return 0;

    const Experiment experiment = Experiment::load(cli.configDir(), cli.text("experiment"));
    const PiFitConfig config = loadPiFitConfig(cli.configDir() + "/pi_fit.yaml");
    const PiGainFit fit(experiment, config);
    std::printf("fit_pi_gains: experiment %s, %d training references, grid %dx%d\n",
                experiment.name().c_str(), experiment.config().training_references,
                config.proportional_points, config.integral_points);
    const PiFitResult result = fit.fit();
    std::printf("grid optimum:  K_P = %.4f  K_I = %.4f  cost = %.9g  (%.2f s)\n",
                result.grid_gains.proportional, result.grid_gains.integral, result.grid_cost,
                result.grid_seconds);
    if (!cli.isSet("quiet")) std::cout << result.ceres_report << "\n";
    std::printf("final gains:   K_P = %.4f  K_I = %.4f  cost = %.9g  |grad| = %.3g  (%.2f s)\n",
                result.gains.proportional, result.gains.integral, result.cost, result.gradient_norm,
                result.refine_seconds);

    std::string output = cli.text("output");
    if (output.empty()) output = "results/pi_gains/" + experiment.name() + ".yaml";
    writePiGains(output, experiment.name(), result.gains, result.cost);
    std::printf("wrote %s\n", output.c_str());
    return 0;
  });
}
