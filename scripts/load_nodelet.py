#!/usr/bin/python3
"""Loads one nodelet into a manager, then exits (`load_nodelet.py TYPE MANAGER`).

`nodelet load` stays alive until its nodelet is unloaded, and under
/use_sim_time every live roscpp process subscribes to /clock: in lock-step
each step's /clock then goes over TCP to every loader. This loader exits once
the manager has the nodelet (it keeps the name, parameters and remappings
the launch gave the loader, as `nodelet load` passes them); the manager
unloads its nodelets when it ends.
"""
import sys

import rospy
from nodelet.srv import NodeletLoad


def main():
    argv = rospy.myargv()
    if len(argv) != 3:
        sys.exit("usage: load_nodelet.py TYPE MANAGER")
    nodelet_type, manager = argv[1], argv[2]
    rospy.init_node("load_nodelet", disable_signals=True)
    remaps = [a.split(":=", 1) for a in sys.argv[1:] if ":=" in a and not a.startswith("__")]
    service = rospy.resolve_name(manager) + "/load_nodelet"
    rospy.wait_for_service(service)
    answer = rospy.ServiceProxy(service, NodeletLoad)(
        name=rospy.get_name(), type=nodelet_type,
        remap_source_args=[rospy.resolve_name(source) for source, _ in remaps],
        remap_target_args=[rospy.resolve_name(target) for _, target in remaps],
        my_argv=[], bond_id="")
    if not answer.success:
        sys.exit(f"load_nodelet: {manager} did not load {nodelet_type} as {rospy.get_name()}")


if __name__ == "__main__":
    main()
