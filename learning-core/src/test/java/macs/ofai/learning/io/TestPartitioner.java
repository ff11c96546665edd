package macs.ofai.learning.io;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * A test-only Partitioner: fixed partitions given as TrajectorySet IDs, plus a free-text note (to
 * carry awkward strings through the XML helpers). Stored by {@link TestPartitionerWriter}, read by
 * {@link TestPartitionerReader}, which resolves the set IDs in the ApplicationSpace read before.
 */
public final class TestPartitioner implements Partitioner {
    private final Part part;
    private final String note;
    private final List<Set<String>> partitions;

    public TestPartitioner(Part part, String note, List<Set<String>> partitions) {
        this.part = part;
        this.note = note;
        this.partitions = new ArrayList<>();
        partitions.forEach(p -> this.partitions.add(new TreeSet<>(p)));
    }

    public String note() {
        return note;
    }

    @Override
    public Part getPart() {
        return part;
    }

    @Override
    public void partition(ApplicationSpace space) {
        throw new UnsupportedOperationException("fixed partitions");
    }

    @Override
    public int getNumberOfPartitions() {
        return partitions.size();
    }

    @Override
    public Set<String> getMembers(int partition) {
        return partitions.get(partition);
    }

    @Override
    public List<Integer> query(TrajectorySet set) {
        List<Integer> out = new ArrayList<>();
        for (int i = 0; i < partitions.size(); i++) {
            if (partitions.get(i).contains(set.getID())) {
                out.add(i);
            }
        }
        return out;
    }

    @Override
    public double[] queryFulfilment(TrajectorySet set) {
        double[] f = new double[partitions.size()];
        for (int p : query(set)) {
            f[p] = 1.0;
        }
        return f;
    }

    @Override
    public Set<String> getRelevantChannels(int partition) {
        return Set.of();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof TestPartitioner t && t.part == part && t.note.equals(note) && t.partitions.equals(partitions);
    }

    @Override
    public int hashCode() {
        return partitions.hashCode();
    }

    @Override
    public String toString() {
        return "TestPartitioner" + partitions;
    }
}
