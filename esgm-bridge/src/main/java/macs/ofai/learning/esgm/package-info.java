/**
 * The bridge from the perception system's Entity Structure Generation Module (ESGM) to the
 * learning architecture (spec 4.1, DESIGN.md section 10): the CORBA client that lists and pulls the
 * ESGM's named streams of EntityFrames ({@link macs.ofai.learning.esgm.EsgmConnection}), the
 * {@link macs.ofai.learning.esgm.DataStructureConverter} that turns attribute-value pairs back into
 * the learning architecture's data types (spec 4.1.2; the table is esgm-bridge/DATA-STRUCTURES.md),
 * and the control module {@link macs.ofai.learning.esgm.BehaviourMonitoringModuleESGM} that cuts
 * the pre-, during- and post-application phases of every behaviour application out of those
 * streams and stores each TrajectorySet into the ApplicationSpace of the behaviour (spec 3.1, 4.1).
 */
package macs.ofai.learning.esgm;
