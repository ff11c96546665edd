/**
 * The robot's ESGM (spec 4.1, figure 2's perception side joined to the learning side): the Kurt2
 * driver's sensor streams and the behaviour state served as ESGM streams over CORBA, so that the
 * BehaviourMonitoringModuleESGM records every behaviour application of the robot as a TrajectorySet,
 * and the robot program that runs the simulated (or real) base, its behaviours and exploration.
 */
package macs.ofai.robot.esgm;
