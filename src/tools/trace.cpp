// Records one test episode of several controllers side by side (input speed,
// reference, clutch torque) for the tracking figures.
#include <cstdio>
#include <sstream>

#include "ppo_tracking/control/controller_set.hpp"
#include "ppo_tracking/control/episode_runner.hpp"
#include "ppo_tracking/io/atomic_file.hpp"
#include "support/command_line.hpp"

using namespace ppo_tracking;

int main(int argc, char** argv) {
  return runTool("trace", [&] {
    CommandLine cli("trace", "Plays one test reference with each controller and writes a CSV.");
    cli.option("experiment", "smooth", "experiment name or YAML path")
        .option("config-dir", "",
                "folder with plant.yaml and experiments/ (default: the package's config)")
        .option("reference", "0", "index of the test reference")
        .option("pi-gains", "", "comma-separated PI gains YAMLs, one PI column each")
        .option("oracle-horizons", "", "comma-separated oracle horizons")
        .option("policies", "", "comma-separated LABEL=WEIGHTS or WEIGHTS")
        .option("output", "", "CSV to write (default: results/<experiment>/trace.csv)");
    if (!cli.parse(argc, argv)) return 0;

    const Experiment experiment = Experiment::load(cli.configDir(), cli.text("experiment"));
    const int index = cli.integer("reference");
    const auto tests = experiment.testReferences();
    if (index < 0 || index >= static_cast<int>(tests.size()))
      throw CommandLineError("--reference: index " + std::to_string(index) + " outside 0.." +
                             std::to_string(tests.size() - 1));
    std::vector<int> horizons;
    for (const std::string& h : cli.list("oracle-horizons"))
      horizons.push_back(parseInteger(h, "--oracle-horizons"));
    std::vector<NamedController> controllers =
        makeControllers(experiment, cli.list("pi-gains"), horizons, cli.list("policies"));

    TrackingEnvironment environment = experiment.makeEnvironment();
    std::vector<Trajectory> trajectories;
    for (NamedController& named : controllers) {
      trajectories.push_back(runEpisode(environment, *named.controller, tests[index]));
      std::printf("%-12s episodic reward %.6g\n", named.label.c_str(),
                  trajectories.back().episodic_reward);
    }

    std::ostringstream csv;
    csv << "step,reference";
    for (const NamedController& named : controllers)
      csv << ",w_in:" << named.label << ",T_cl:" << named.label;
    csv << "\n";
    csv.precision(12);
    const int steps = tests[index].steps();
    for (int k = 0; k <= steps; ++k) {
      csv << k << ',' << tests[index].at(k);
      for (const Trajectory& t : trajectories) {
        csv << ',' << t.input_speed[k] << ',';
        if (k < steps) csv << t.clutch_torque[k];
      }
      csv << "\n";
    }
    std::string output = cli.text("output");
    if (output.empty()) output = "results/" + experiment.name() + "/trace.csv";
    writeFileAtomically(output, csv.str());
    std::printf("wrote %s\n", output.c_str());
    return 0;
  });
}
