# diagnostic_aggregator analyzers of the graph (launch/diagnostics.launch):
# `rosdiagnostic` then shows "/ppo_tracking/<node>/<task>". Each node
# publishes its statuses "/<node>: <task>" once a second
# (src/nodes/node_diagnostics.cpp); a node silent for 5 s is stale.
analyzers:
  ppo_tracking:
    type: diagnostic_aggregator/AnalyzerGroup
    path: ppo_tracking
    analyzers:
      plant:
        type: diagnostic_aggregator/GenericAnalyzer
        path: plant
        find_and_remove_prefix: '/plant: '
        timeout: 5.0
      reference:
        type: diagnostic_aggregator/GenericAnalyzer
        path: reference
        find_and_remove_prefix: '/reference: '
        timeout: 5.0
      controller:
        type: diagnostic_aggregator/GenericAnalyzer
        path: controller
        find_and_remove_prefix: ['/pi_controller: ', '/oracle: ', '/ppo_policy: ']
        timeout: 5.0
