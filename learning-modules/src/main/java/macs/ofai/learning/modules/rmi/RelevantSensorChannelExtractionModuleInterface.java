package macs.ofai.learning.modules.rmi;

import java.rmi.RemoteException;
import java.rmi.Remote;
import java.util.Set;

import macs.ofai.learning.channelExtraction.ChannelExtractor;

/**
 * A module that creates ChannelExtractors for the partitions of an ApplicationSpace, finding the
 * channels relevant for the outcome or for the cues (spec 3.1, 3.3.4). The space must have been
 * partitioned first.
 */
public interface RelevantSensorChannelExtractionModuleInterface extends Remote {

    /** The module's ID; the ChannelExtractor it makes is stored in the space under this name. */
    String getID() throws RemoteException;

    /** OUTCOME or CUE (config parameter Type). */
    ChannelExtractor.Type getType() throws RemoteException;

    /**
     * Requests the space, extracts the relevant channels of every partition of the Partitioner
     * named {@code partitionerName}, stores the ChannelExtractor back under {@link #getID()}.
     *
     * @return the new ChannelExtractor (a copy)
     * @throws IllegalArgumentException if there is no such space or no such Partitioner in it
     */
    ChannelExtractor extractRelevantSensorChannels(ApplicationSpacesModuleInterface appModule,
            String applicationSpaceID, String partitionerName) throws RemoteException;

    /**
     * The spec's form (3.3.4): extracts as above with the space's Partitioner (the one named by
     * parameter Partitioner where the config gives it, else the only one in the space) and
     * returns the relevant channels of partition {@code part}.
     *
     * @return the relevant channels of partition {@code part}; empty where it has none or does not exist
     * @throws IllegalArgumentException if there is no such space, or no Partitioner, or several
     *         and none configured
     */
    Set<String> extractRelevantSensorChannels(ApplicationSpacesModuleInterface appModule,
            String applicationSpaceID, int part) throws RemoteException;
}
