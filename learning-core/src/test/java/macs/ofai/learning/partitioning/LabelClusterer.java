package macs.ofai.learning.partitioning;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

import macs.ofai.learning.clustering.Clusterer;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;

/** A Clusterer with given labels, for graph tests on random assignments. */
record LabelClusterer(String trajectoryID, String comparatorName, Map<String, Integer> labels) implements Clusterer {

    LabelClusterer {
        labels = Collections.unmodifiableMap(new LinkedHashMap<>(labels));
    }

    @Override
    public String getTrajectoryID() {
        return trajectoryID;
    }

    @Override
    public String getComparatorName() {
        return comparatorName;
    }

    @Override
    public Part getPart() {
        return Part.POST;
    }

    @Override
    public int getNumberOfClusters() {
        return labels.values().stream().mapToInt(Integer::intValue).max().orElse(-1) + 1;
    }

    @Override
    public Map<String, Integer> getAssignments() {
        return labels;
    }

    @Override
    public int clusterOf(String trajectorySetID) {
        return labels.getOrDefault(trajectorySetID, UNKNOWN);
    }

    @Override
    public int cluster(GenericTrajectory<?> trajectory) {
        throw new UnsupportedOperationException();
    }
}
