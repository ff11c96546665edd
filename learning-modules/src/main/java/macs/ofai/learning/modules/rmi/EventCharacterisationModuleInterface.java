package macs.ofai.learning.modules.rmi;

import java.rmi.Remote;
import java.rmi.RemoteException;

import macs.ofai.learning.characterisation.EventCharacteriser;

/**
 * A module that creates EventCharacterisers for the relevant channels the ChannelExtractors of an
 * ApplicationSpace found: what the cue and the outcome events of each partition look like
 * (spec 3.1).
 */
public interface EventCharacterisationModuleInterface extends Remote {

    /** The module's ID. */
    String getID() throws RemoteException;

    /**
     * Requests the space, characterises the events of every partition of Partitioner
     * {@code partitionerName} on the channels of ChannelExtractor {@code channelExtractorName},
     * and stores the EventCharacteriser in the space under
     * {@code <module ID>-<channelExtractorName>}.
     *
     * @return the new EventCharacteriser (a copy)
     * @throws IllegalArgumentException if there is no such space, Partitioner or ChannelExtractor
     */
    EventCharacteriser characteriseEvents(ApplicationSpacesModuleInterface appModule, String applicationSpaceID,
            String partitionerName, String channelExtractorName) throws RemoteException;

    /** The name under which {@link #characteriseEvents} stores its result for that extractor. */
    String characteriserName(String channelExtractorName) throws RemoteException;
}
