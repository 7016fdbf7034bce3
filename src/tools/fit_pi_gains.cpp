// Fits the PI gains of an experiment offline and writes them for the PI node.
#include <cstdio>
#include <iostream>

#include "ppo_tracking/control/pi_gain_fit.hpp"
#include "support/command_line.hpp"
#include "support/tool_options.hpp"

using namespace ppo_tracking;

int main(int argc, char** argv) {
  CLI::App app{"", "fit_pi_gains"};
  FitPiGainsOptions o;
  declareOptions(app, o);
  return runTool(app, argc, argv, [&] {
    const std::string config_dir = configDirOrPackage(o.config_dir);
    const Experiment experiment = Experiment::load(config_dir, o.experiment);
    PiFitConfig config = loadPiFitConfig(config_dir + "/pi_fit.yaml");
    if (o.nonnegative_integral) config.nonnegative_integral = true;
    PiForm form;
    if (o.error_reference == "next") form.error_reference = PiErrorReference::Next;
    form.conditional_integration = o.conditional_integration;
    const PiGainFit fit(experiment, config, form);
    std::printf(
        "fit_pi_gains: experiment %s, %s, %d training references, grid %dx%d on %d thread(s)%s\n",
        experiment.name().c_str(), form.name().c_str(), experiment.config().training_references,
        config.proportional_points, config.integral_points, o.jobs,
        config.nonnegative_integral ? ", K_I >= 0" : "");
    const PiFitResult result = fit.fit(o.jobs);
    std::printf("grid optimum:  K_P = %.4f  K_I = %.4f  cost = %.9g  (%.2f s)\n",
                result.grid_gains.proportional, result.grid_gains.integral, result.grid_cost,
                result.grid_seconds);
    if (!o.quiet) std::cout << result.ceres_report << "\n";
    std::printf("final gains:   K_P = %.4f  K_I = %.4f  cost = %.9g  |grad| = %.3g  (%.2f s)\n",
                result.gains.proportional, result.gains.integral, result.cost, result.gradient_norm,
                result.refine_seconds);
    if (result.on_bound)
      std::printf("on the bound K_I = 0: d cost / d K_I = %.3g (>= 0: the bound is optimal)\n",
                  result.gradient[1]);

    const std::string output =
        o.output.empty() ? "results/pi_gains/" + experiment.name() + ".yaml" : o.output;
    writePiGains(output, experiment.name(), result.gains, result.cost);
    std::printf("wrote %s\n", output.c_str());
    return 0;
  });
}
