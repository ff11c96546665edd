package macs.ofai.learning.characterisation;

import java.io.Serializable;
import java.util.List;
import java.util.Set;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Describes the events of an ApplicationSpace on its relevant channels (spec 3.1): what the cue
 * (pre-application) and the outcome (post-application) of each partition look like. The learning
 * architecture provides trajectory prototypes ({@link PrototypeEventCharacteriser}) and a neural
 * network that predicts the outcome from the cue ({@link NeuralNetworkEventCharacteriser}), spec 4.2.
 *
 * <p>Implementations are Serializable (they cross RMI by value) and stored through an
 * {@link macs.ofai.learning.io.eventCharacteriser.EventCharacteriserWriter}.
 */
public interface EventCharacteriser extends Serializable {

    /**
     * Characterises each partition of {@code partitioner} on the channels {@code channels} found,
     * replacing what was characterised before. On an exception nothing is replaced.
     *
     * @param space       the ApplicationSpace the partitioner learned on
     * @param partitioner its learned Partitioner
     * @param channels    a ChannelExtractor run on that partitioner, or null where there is none
     *                    (each implementation says what it uses then)
     * @throws EventCharacterisationException if the inputs cannot be characterised (the message
     *                                        says which set, channel or partition)
     */
    void characterise(ApplicationSpace space, Partitioner partitioner, ChannelExtractor channels);

    /** Whether {@link #characterise} has succeeded at least once (or a stored one was read). */
    boolean isCharacterised();

    /**
     * What made the current characterisation.
     *
     * @throws IllegalStateException before anything was characterised
     */
    Provenance getProvenance();

    /** The channels (trajectory IDs) described, in ID order; empty before anything was characterised. */
    Set<String> getCharacterisedChannels();

    /**
     * What the last characterisation skipped and why ("partition 2 has no member", "channel 'X'
     * missing in TrajectorySets [ts04]"), one line each; empty where nothing was skipped.
     */
    List<String> getNotes();
}
