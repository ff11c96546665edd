package macs.ofai.learning.characterisation;

import java.io.Serial;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * A test-only Partitioner that knows the answer: a TrajectorySet's partition is the last value of
 * its Index channel {@code labelChannel}, or the one a fixed map gives its ID; -1 where it has
 * neither (or the label is outside 0 … partitions−1). Relevant channels are given.
 */
final class LabelPartitioner implements Partitioner {
    @Serial
    private static final long serialVersionUID = 1L;

    private final String labelChannel;
    private final Map<String, Integer> fixed;
    private final int partitions;
    private final Map<Integer, Set<String>> relevant;
    private final TreeMap<Integer, TreeSet<String>> members = new TreeMap<>();

    LabelPartitioner(String labelChannel, int partitions, Map<Integer, Set<String>> relevant) {
        this(labelChannel, Map.of(), partitions, relevant);
    }

    LabelPartitioner(Map<String, Integer> fixed, int partitions, Map<Integer, Set<String>> relevant) {
        this(null, fixed, partitions, relevant);
    }

    private LabelPartitioner(String labelChannel, Map<String, Integer> fixed, int partitions,
            Map<Integer, Set<String>> relevant) {
        this.labelChannel = labelChannel;
        this.fixed = Map.copyOf(fixed);
        this.partitions = partitions;
        this.relevant = Map.copyOf(relevant);
    }

    @Override
    public Part getPart() {
        return Part.POST;
    }

    @Override
    public void partition(ApplicationSpace space) {
        members.clear();
        for (int p = 0; p < partitions; p++) {
            members.put(p, new TreeSet<>());
        }
        for (TrajectorySet s : space.getTrajectorySets()) {
            int p = label(s);
            if (p >= 0) {
                members.get(p).add(s.getID());
            }
        }
    }

    private int label(TrajectorySet s) {
        Integer f = fixed.get(s.getID());
        if (f != null) {
            return f < partitions ? f : -1;
        }
        if (labelChannel == null) {
            return -1;
        }
        GenericTrajectory<?> t = s.getTrajectory(labelChannel);
        if (t == null || t.isEmpty() || !(t.getData(t.size() - 1) instanceof Index i)) {
            return -1;
        }
        return i.value() >= 0 && i.value() < partitions ? i.value() : -1;
    }

    @Override
    public int getNumberOfPartitions() {
        return partitions;
    }

    @Override
    public Set<String> getMembers(int partition) {
        return members.getOrDefault(partition, new TreeSet<>());
    }

    @Override
    public List<Integer> query(TrajectorySet set) {
        int p = label(set);
        List<Integer> out = new ArrayList<>();
        if (p >= 0) {
            out.add(p);
        }
        return out;
    }

    @Override
    public double[] queryFulfilment(TrajectorySet set) {
        double[] f = new double[partitions];
        int p = label(set);
        if (p >= 0) {
            f[p] = 1.0;
        }
        return f;
    }

    @Override
    public Set<String> getRelevantChannels(int partition) {
        return relevant.getOrDefault(partition, Set.of());
    }
}
