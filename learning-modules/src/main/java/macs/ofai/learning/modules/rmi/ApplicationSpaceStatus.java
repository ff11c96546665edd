package macs.ofai.learning.modules.rmi;

import java.io.Serial;
import java.io.Serializable;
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
 */
public record ApplicationSpaceStatus(String applicationSpaceID, int trajectorySets, long trajectorySetAdds,
        Set<String> trajectorySetIDs, Map<String, Long> partitioners, Map<String, Long> channelExtractors,
        Map<String, Long> eventCharacterisers) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public ApplicationSpaceStatus {
        // a sorted set travels element by element; Set.copyOf's form claims one array of them all,
        // which the deserialisation filter bounds (SerialFilter.MAX_ARRAY)
        trajectorySetIDs = java.util.Collections.unmodifiableSortedSet(new java.util.TreeSet<>(trajectorySetIDs));
        partitioners = Map.copyOf(partitioners);
        channelExtractors = Map.copyOf(channelExtractors);
        eventCharacterisers = Map.copyOf(eventCharacterisers);
    }
}
