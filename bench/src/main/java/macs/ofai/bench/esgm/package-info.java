/**
 * Benchmarks of the ESGM bridge (spec 4.1): frames per second pulled over IIOP by JacORB alone,
 * pulled and converted, and pulled, converted, cut into TrajectorySets and stored by the
 * BehaviourMonitoringModuleESGM, all against the ESGM simulator on loopback in the same run.
 */
package macs.ofai.bench.esgm;
