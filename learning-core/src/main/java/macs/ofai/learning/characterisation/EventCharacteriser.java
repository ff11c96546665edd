package macs.ofai.learning.characterisation;

import java.io.Serializable;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Describes the events of an ApplicationSpace on its relevant channels (spec 3.1): what the cue
 * (pre-application) and the outcome (post-application) of each partition look like.
 */
public interface EventCharacteriser extends Serializable {

    /**
     * Characterises each partition of {@code partitioner} on the channels {@code channels} found,
     * replacing what was characterised before.
     */
    void characterise(ApplicationSpace space, Partitioner partitioner, ChannelExtractor channels);
}
