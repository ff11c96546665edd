package macs.ofai.learning.modules.rmi;

import java.io.Serial;
import java.io.Serializable;
import java.util.Collections;
import java.util.Map;
import java.util.SortedMap;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.TreeSet;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * What was learned of a space, without its trajectories
 * ({@link ApplicationSpacesModuleInterface#getDerivedObjects}): its Partitioners (detached: the
 * trajectories a GraphPartitioner's Clusterers keep of their members stay behind;
 * {@link #into} attaches them to the receiver's copy of the sets), ChannelExtractors and
 * EventCharacterisers by name, and the IDs of its TrajectorySets.
 *
 * @param applicationSpaceID the space
 * @param revision           the space's revision they were read at
 * @param trajectorySetIDs   the IDs of the space's sets
 * @param partitioners       by name
 * @param channelExtractors  by name
 * @param eventCharacterisers by name
 */
public record DerivedObjects(String applicationSpaceID, long revision, SortedSet<String> trajectorySetIDs,
        SortedMap<String, Partitioner> partitioners, SortedMap<String, ChannelExtractor> channelExtractors,
        SortedMap<String, EventCharacteriser> eventCharacterisers) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public DerivedObjects {
        trajectorySetIDs = Collections.unmodifiableSortedSet(new TreeSet<>(trajectorySetIDs));
        partitioners = Collections.unmodifiableSortedMap(new TreeMap<>(partitioners));
        channelExtractors = Collections.unmodifiableSortedMap(new TreeMap<>(channelExtractors));
        eventCharacterisers = Collections.unmodifiableSortedMap(new TreeMap<>(eventCharacterisers));
    }

    /** The derived objects of {@code space} at {@code revision}. */
    public static DerivedObjects of(ApplicationSpace space, long revision) {
        TreeMap<String, Partitioner> detached = new TreeMap<>();
        space.getPartitioners().forEach((n, p) -> detached.put(n, p.detached()));
        return new DerivedObjects(space.getID(), revision, new TreeSet<>(space.getTrajectorySetIDs()),
                detached, new TreeMap<>(space.getChannelExtractors()),
                new TreeMap<>(space.getEventCharacterisers()));
    }

    /** The number of TrajectorySets of the space. */
    public int size() {
        return trajectorySetIDs.size();
    }

    /** A partitioner by name, or null. */
    public Partitioner partitioner(String name) {
        return partitioners.get(name);
    }

    /**
     * Every derived object, for a copy of the space: put into {@code space}, which holds the sets
     * (the partitioners attached to its trajectories).
     *
     * @throws IllegalArgumentException where {@code space} lacks a trajectory a partitioner clustered
     */
    public void into(ApplicationSpace space) {
        Map<String, Partitioner> p = partitioners;
        p.forEach((n, x) -> space.addPartitioner(n, x.attach(space)));
        channelExtractors.forEach(space::addChannelExtractor);
        eventCharacterisers.forEach(space::addEventCharacteriser);
    }
}
