package macs.ofai.learning.modules.rmi;

import java.io.Serial;
import java.io.Serializable;
import java.time.Instant;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * A summary of one ApplicationSpace as an ApplicationSpacesModule holds it: the number of
 * TrajectorySets, how many were added since the module started counting (every add counts, a
 * replacement too), and for each stored Partitioner, ChannelExtractor and EventCharacteriser its
 * revision (how many times one of that name was stored; grows by one each time).
 *
 * @param applicationSpaceID  the space
 * @param trajectorySets      the number of TrajectorySets now held
 * @param trajectorySetAdds   the number of adds since the space was created or read (monotonic)
 * @param trajectorySetIDs    the IDs of the sets now held
 * @param partitioners        name to revision
 * @param channelExtractors   name to revision
 * @param eventCharacterisers name to revision
 * @param learned             what each stored Partitioner, ChannelExtractor and EventCharacteriser
 *                            learned, and when
 */
public record ApplicationSpaceStatus(String applicationSpaceID, int trajectorySets, long trajectorySetAdds,
        Set<String> trajectorySetIDs, Map<String, Long> partitioners, Map<String, Long> channelExtractors,
        Map<String, Long> eventCharacterisers, List<Learned> learned) implements Serializable {
    @Serial
    private static final long serialVersionUID = 2L;

    /** What a stored object is. */
    public enum Kind { PARTITIONER, CHANNEL_EXTRACTOR, EVENT_CHARACTERISER }

    /**
     * One stored object of the space, summarised.
     *
     * @param kind       what it is
     * @param name       its name in the space
     * @param revision   how many times one of that name was stored
     * @param learned    when it was made (its provenance, or when it was stored), or null where unknown
     * @param className  its class
     * @param partitions the partitions (DSGs) it has; 0 where it has none
     * @param channels   for a ChannelExtractor its relevant channels (all partitions), for an
     *                   EventCharacteriser the channels it describes; empty otherwise
     * @param accuracy   for a characteriser that measures one, its accuracy on held-out sets, or null
     * @param sets       the number of TrajectorySets it was made from, or -1 where unknown
     */
    public record Learned(Kind kind, String name, long revision, Instant learned, String className, int partitions,
            Set<String> channels, Double accuracy, int sets) implements Serializable {
        @Serial
        private static final long serialVersionUID = 1L;

        public Learned {
            channels = Set.copyOf(channels);
        }
    }

    public ApplicationSpaceStatus {
        // a sorted set travels element by element; Set.copyOf's form claims one array of them all,
        // which the deserialisation filter bounds (SerialFilter.MAX_ARRAY)
        trajectorySetIDs = java.util.Collections.unmodifiableSortedSet(new java.util.TreeSet<>(trajectorySetIDs));
        partitioners = Map.copyOf(partitioners);
        channelExtractors = Map.copyOf(channelExtractors);
        eventCharacterisers = Map.copyOf(eventCharacterisers);
        learned = List.copyOf(learned);
    }
}
