package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.Collections;
import java.util.SortedSet;
import java.util.TreeSet;

/**
 * A DSG of a behaviour's current learning whose predictions failed beyond the repository's limit
 * (spec 5.1.5: "elimination of useless data and correction of the learning process"): the learning
 * should re-partition the space with TrajectorySets newer than {@code trajectorySetIDs}.
 *
 * @param behaviour        the behaviour (ApplicationSpace ID)
 * @param partitioner      the name of the Partitioner in that space
 * @param runID            the learning run
 * @param dsg              the partition (DSG) number
 * @param uses             usage reports when it was marked
 * @param failures         failed predictions when it was marked
 * @param markedAtMillis   when it was marked (epoch milliseconds)
 * @param trajectorySetIDs the TrajectorySets the run was learned from
 */
public record DoubtfulDsg(String behaviour, String partitioner, long runID, int dsg, int uses, int failures,
        long markedAtMillis, SortedSet<String> trajectorySetIDs) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public DoubtfulDsg {
        trajectorySetIDs = Collections.unmodifiableSortedSet(new TreeSet<>(trajectorySetIDs));
    }
}
