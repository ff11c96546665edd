package macs.ofai.learning.modules.rmi;

import java.rmi.RemoteException;
import java.util.Set;

/**
 * A module that observes the Partitioners of the ApplicationSpaces in an
 * {@link ApplicationSpacesModuleInterface} and invokes
 * {@link RelevantSensorChannelExtractionModuleInterface#extractRelevantSensorChannels} whenever a
 * Partitioner changed (spec 3.1).
 */
public interface RelevantSensorChannelExtractionControlModule extends ControlModule {

    /** Checks now; @return the IDs of the spaces whose channels were extracted by this check. */
    Set<String> checkNow() throws RemoteException;
}
