package macs.ofai.learning.partitioning;

import java.io.Serializable;
import java.util.List;
import java.util.Set;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;

/**
 * Divides an ApplicationSpace into partitions that stand for the results of applying its behaviour
 * (spec 3.1, 3.3.2), and says which partitions a TrajectorySet belongs to.
 *
 * <p>Partitions are numbered 0, 1, … . Implementations are Serializable (they cross RMI by value)
 * and stored through a {@link macs.ofai.learning.io.partitioner.PartitionerWriter}.
 */
public interface Partitioner extends Serializable {

    /** The part of the trajectories this partitioner works on. */
    Part getPart();

    /** Learns the partitions of {@code space}, replacing what was learned before. */
    void partition(ApplicationSpace space);

    /** The number of partitions learned. */
    int getNumberOfPartitions();

    /** The IDs of the learned TrajectorySets in partition {@code partition}. */
    Set<String> getMembers(int partition);

    /**
     * The partitions {@code set} fulfils, in ascending order; empty where the situation is
     * unknown (spec 5.1.6) and the set should be kept for relearning.
     */
    List<Integer> query(TrajectorySet set);

    /**
     * For each partition, the fraction in [0, 1] of its conditions that {@code set} fulfils
     * (spec 5.1.6's qualitative statement).
     */
    double[] queryFulfilment(TrajectorySet set);

    /**
     * The one partition {@code set} belongs to: of the fulfilled partitions the one with the fewest
     * members (partitions can nest: "lifted" inside "touched"), ties to the lower number; -1 where
     * none is fulfilled.
     */
    default int partitionOf(TrajectorySet set) {
        return partitionOf(query(set));
    }

    /**
     * The one partition of a set that fulfils {@code fulfilled} (as {@link #query} returns them):
     * the one with the fewest members, ties to the lower number; -1 where the list is empty.
     */
    default int partitionOf(List<Integer> fulfilled) {
        int best = -1;
        int bestSize = Integer.MAX_VALUE;
        for (int p : fulfilled) {
            int n = getMembers(p).size();
            if (n < bestSize) {
                best = p;
                bestSize = n;
            }
        }
        return best;
    }

    /** The trajectory IDs that define partition {@code partition} (its relevant channels). */
    Set<String> getRelevantChannels(int partition);

    /**
     * This partitioner without the trajectories it keeps of its space (to send where the receiver
     * holds them: DESIGN 9); one that keeps none returns itself.
     */
    default Partitioner detached() {
        return this;
    }

    /** This partitioner with what {@link #detached} left out taken from {@code space} again. */
    default Partitioner attach(ApplicationSpace space) {
        return this;
    }
}
