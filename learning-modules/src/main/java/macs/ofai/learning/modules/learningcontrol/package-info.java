/**
 * The sub-modules of the Learning Control (spec 3.1, 3.3.3, 4.2): counter-based partitioning
 * control, channel-extraction control, event-characterisation control and the data supply into
 * the Affordance Representation Repository; each observes an ApplicationSpacesModule over RMI
 * every {@code UpdateInterval} seconds. (BehaviourMonitoringModuleESGM lives in esgm-bridge.)
 */
package macs.ofai.learning.modules.learningcontrol;
