package macs.ofai.learning.partitioning;

import java.io.Serializable;
import java.util.List;
import java.util.SortedSet;
import java.util.TreeSet;
import java.util.Collections;

/**
 * A Dependency Sub-Graph (spec 5.1.5): a component of the summarised dependency graph with two or
 * more nodes. Every node of a DSG has the same extension: the TrajectorySets it describes.
 *
 * @param number    the DSG's number, by the smallest TrajectorySet ID in its extension
 * @param nodes     the nodes, sorted
 * @param extension the IDs of the TrajectorySets described
 */
public record DependencySubGraph(int number, List<DependencyNode> nodes, SortedSet<String> extension)
        implements Serializable {

    public DependencySubGraph {
        nodes = List.copyOf(new TreeSet<>(nodes));
        extension = Collections.unmodifiableSortedSet(new TreeSet<>(extension));
    }

    /** The trajectory IDs of the nodes: the relevant channels (spec 5.5). */
    public SortedSet<String> trajectoryIDs() {
        TreeSet<String> ids = new TreeSet<>();
        nodes.forEach(n -> ids.add(n.trajectoryID()));
        return Collections.unmodifiableSortedSet(ids);
    }
}
