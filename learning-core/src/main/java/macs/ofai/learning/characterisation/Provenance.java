package macs.ofai.learning.characterisation;

import java.io.Serial;
import java.io.Serializable;
import java.util.Map;
import java.util.Objects;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * What made an event characterisation (spec 3.1): the ApplicationSpace, the Partitioner and the
 * ChannelExtractor it was derived from and how many TrajectorySets it saw.
 *
 * @param applicationSpace      the ID of the ApplicationSpace characterised
 * @param partitionerName       the name under which the space holds the Partitioner, or "" where it
 *                              holds it under none
 * @param partitionerClass      the Partitioner's class name
 * @param part                  the Part the Partitioner works on (its {@code getPart()})
 * @param channelExtractorName  the name under which the space holds the ChannelExtractor, or ""
 * @param channelExtractorClass the ChannelExtractor's class name, or "" where none was given
 * @param channelExtractorType  CUE or OUTCOME, or "" where no ChannelExtractor was given
 * @param numberOfPartitions    the number of partitions the Partitioner had learned
 * @param numberOfSets          the number of TrajectorySets in the space when it was characterised
 */
public record Provenance(String applicationSpace, String partitionerName, String partitionerClass, String part,
        String channelExtractorName, String channelExtractorClass, String channelExtractorType,
        int numberOfPartitions, int numberOfSets) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public Provenance {
        Objects.requireNonNull(applicationSpace, "applicationSpace");
        Objects.requireNonNull(partitionerName, "partitionerName");
        Objects.requireNonNull(partitionerClass, "partitionerClass");
        Objects.requireNonNull(part, "part");
        Objects.requireNonNull(channelExtractorName, "channelExtractorName");
        Objects.requireNonNull(channelExtractorClass, "channelExtractorClass");
        Objects.requireNonNull(channelExtractorType, "channelExtractorType");
        if (numberOfPartitions < 0 || numberOfSets < 0) {
            throw new IllegalArgumentException("Provenance: negative count");
        }
    }

    /** The provenance of characterising {@code space} with these objects ({@code channels} may be null). */
    public static Provenance of(ApplicationSpace space, Partitioner partitioner, ChannelExtractor channels) {
        return new Provenance(space.getID(), nameIn(space.getPartitioners(), partitioner),
                partitioner.getClass().getName(), String.valueOf(partitioner.getPart()),
                channels == null ? "" : nameIn(space.getChannelExtractors(), channels),
                channels == null ? "" : channels.getClass().getName(),
                channels == null ? "" : String.valueOf(channels.getType()),
                partitioner.getNumberOfPartitions(), space.size());
    }

    /** The first name under which {@code map} holds {@code object} itself (not an equal one), or "". */
    private static String nameIn(Map<String, ?> map, Object object) {
        for (Map.Entry<String, ?> e : map.entrySet()) {
            if (e.getValue() == object) {
                return e.getKey();
            }
        }
        return "";
    }
}
