/**
 * An ESGM simulator (spec 4.1; DESIGN.md section 10): a CORBA server of the project's ESGM
 * interface that plays scripted perception streams of a robot applying behaviours with varying
 * outcomes, so that the whole pipeline (ESGM, BehaviourMonitoringModuleESGM, ApplicationSpacesModule,
 * partitioning) runs without a robot. {@link macs.ofai.learning.esgm.simulator.EsgmSimulator} is
 * the command and the test fixture, {@link macs.ofai.learning.esgm.simulator.SimulationScript}
 * the script and its text format, {@link macs.ofai.learning.esgm.simulator.LiftingSession} the
 * scripted lifting experiment.
 */
package macs.ofai.learning.esgm.simulator;
