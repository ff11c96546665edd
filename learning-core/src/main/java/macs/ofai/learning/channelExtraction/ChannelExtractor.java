package macs.ofai.learning.channelExtraction;

import java.io.Serializable;
import java.util.Set;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Finds, for each partition of an ApplicationSpace, the sensor channels (trajectory IDs) that are
 * representative of it (spec 3.1, 3.3.4): for the outcome ({@link Type#OUTCOME}, post-application
 * phase) or for the cues ({@link Type#CUE}, pre-application phase).
 */
public interface ChannelExtractor extends Serializable {

    /** What the channels are extracted for. */
    enum Type {
        /** Channels that describe the outcome of the application (post-application phase). */
        OUTCOME,
        /** Channels that predict the outcome (pre-application phase). */
        CUE;

        /** Parses a config value, naming the parameter in the error. */
        public static Type parse(String value, String parameter) {
            String v = value == null ? "" : value.strip();
            for (Type t : values()) {
                if (t.name().equalsIgnoreCase(v)) {
                    return t;
                }
            }
            throw new IllegalArgumentException("parameter " + parameter + ": '" + v + "' is not OUTCOME or CUE");
        }
    }

    /** OUTCOME or CUE. */
    Type getType();

    /** Extracts the relevant channels of every partition that {@code partitioner} learned on {@code space}. */
    void extract(ApplicationSpace space, Partitioner partitioner);

    /** The number of partitions channels were extracted for. */
    int getNumberOfPartitions();

    /** The relevant channels of partition {@code partition}, in ID order; empty where none. */
    Set<String> getRelevantChannels(int partition);
}
