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
        .option("error-reference", "current",
                "the error's reference value: 'current' (e_k = w_in,k - r_k) or 'next' "
                "(e_k = w_in,k - r_k+1, the paper's PI, \"PI+1\")")
        .flag("conditional-integration",
              "anti-windup: no integration while T_cap is clamped at 0 and the error pushes it "
              "lower")
        .flag("nonnegative-integral", "constrain K_I >= 0")
        .flag("quiet", "print the result only, not Ceres' full report");
    if (!cli.parse(argc, argv)) return 0;

    const Experiment experiment = Experiment::load(cli.configDir(), cli.text("experiment"));
    PiFitConfig config = loadPiFitConfig(cli.configDir() + "/pi_fit.yaml");
    if (cli.isSet("nonnegative-integral")) config.nonnegative_integral = true;
    PiForm form;
    const std::string reference = cli.text("error-reference");
    if (reference != "current" && reference != "next")
      throw CommandLineError("--error-reference: expected current or next, got '" + reference +
                             "'");
    form.error_reference = reference == "next" ? PiErrorReference::Next : PiErrorReference::Current;
    form.conditional_integration = cli.isSet("conditional-integration");
    const PiGainFit fit(experiment, config, form);
    std::printf("fit_pi_gains: experiment %s, %s, %d training references, grid %dx%d%s\n",
                experiment.name().c_str(), form.name().c_str(),
                experiment.config().training_references, config.proportional_points,
                config.integral_points, config.nonnegative_integral ? ", K_I >= 0" : "");
    const PiFitResult result = fit.fit();
    std::printf("grid optimum:  K_P = %.4f  K_I = %.4f  cost = %.9g  (%.2f s)\n",
                result.grid_gains.proportional, result.grid_gains.integral, result.grid_cost,
                result.grid_seconds);
    if (!cli.isSet("quiet")) std::cout << result.ceres_report << "\n";
    std::printf("final gains:   K_P = %.4f  K_I = %.4f  cost = %.9g  |grad| = %.3g  (%.2f s)\n",
                result.gains.proportional, result.gains.integral, result.cost, result.gradient_norm,
                result.refine_seconds);
    if (result.on_bound)
      std::printf("on the bound K_I = 0: d cost / d K_I = %.3g (>= 0: the bound is optimal)\n",
                  result.gradient[1]);

    std::string output = cli.text("output");
    if (output.empty()) output = "results/pi_gains/" + experiment.name() + ".yaml";
    writePiGains(output, experiment.name(), result.gains, result.cost);
    std::printf("wrote %s\n", output.c_str());
    return 0;
  });
}
