package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.Collections;
import java.util.List;
import java.util.Objects;
import java.util.SortedSet;
import java.util.TreeSet;

import macs.ofai.learning.partitioning.DependencyNode;

/**
 * The provenance of one partition of a learned Partitioner, as the repository keeps it: the
 * TrajectorySets the partition was learned from and, for a GraphPartitioner, the nodes of its
 * Dependency Sub-Graph (spec 5.1.5).
 *
 * @param number  the partition number (the DSG's position in the partitioner)
 * @param members the IDs of the learned TrajectorySets in the partition, kept sorted
 * @param dsg     the DSG's nodes (trajectory ID, comparator, clusters); empty for another kind of Partitioner
 */
public record LearnedPartition(int number, SortedSet<String> members, List<DependencyNode> dsg) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** @throws IllegalArgumentException for a negative number */
    public LearnedPartition {
        if (number < 0) {
            throw new IllegalArgumentException("partition number " + number + " is negative");
        }
        members = Collections.unmodifiableSortedSet(new TreeSet<>(Objects.requireNonNull(members, "members")));
        dsg = List.copyOf(dsg);
    }
}
