package macs.ofai.learning.modules.rmi;

import java.io.Serial;
import java.io.Serializable;
import java.util.List;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeSet;

import macs.ofai.learning.data.TrajectorySet;

/**
 * The TrajectorySets of a space that were added or replaced after a revision
 * ({@link ApplicationSpacesModuleInterface#getTrajectorySetsSince}): what a module holding a copy of
 * the space needs to bring it up to date, and no more.
 *
 * @param applicationSpaceID the space
 * @param epoch              the serving module's run: revisions count anew when it restarts, so a
 *                           copy made in another epoch must be made again ({@code revision} -1)
 * @param revision           the space's revision now: ask for the sets since this one next time
 * @param sets               the sets added or replaced after the revision asked for, in ID order
 * @param trajectorySetIDs   the IDs of every set the space holds now (a copy keeps only these)
 */
public record SetsSince(String applicationSpaceID, long epoch, long revision, List<TrajectorySet> sets,
        SortedSet<String> trajectorySetIDs) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public SetsSince {
        sets = List.copyOf(sets);
        trajectorySetIDs = java.util.Collections.unmodifiableSortedSet(new TreeSet<>(trajectorySetIDs));
    }

    /** The IDs of {@link #sets}. */
    public Set<String> setIDs() {
        Set<String> out = new TreeSet<>();
        sets.forEach(s -> out.add(s.getID()));
        return out;
    }
}
