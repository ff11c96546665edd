/**
 * The main modules of the learning architecture as Java RMI remotes (spec 3.3):
 * ApplicationSpacesModule, PartitioningModule, RelevantSensorChannelExtractionModule and
 * EventCharacterisationModule. Each has a {@code (ParameterProvider)} constructor and is run by
 * {@link macs.ofai.learning.modules.management.ModuleManager} from an LAModule config file.
 */
package macs.ofai.learning.modules;
