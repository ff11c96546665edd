package macs.ofai.learning.clustering;

import java.io.Serializable;
import java.util.Map;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;

/**
 * Groups the trajectories of one trajectory ID by one comparator (spec 5.1.1). Clusters are
 * numbered 0, 1, … ; {@link #UNKNOWN} stands for a trajectory that falls in none.
 *
 * <p>This is an interface so that other clustering methods can replace the threshold method
 * without any other change (spec 5.1.1).
 */
public interface Clusterer extends Serializable {

    /** The cluster number of a trajectory that belongs to no cluster. */
    int UNKNOWN = -1;

    /** The ID of the trajectories clustered. */
    String getTrajectoryID();

    /** The display name of the comparator used. */
    String getComparatorName();

    /** The part of each trajectory that is compared. */
    Part getPart();

    /** The number of clusters. */
    int getNumberOfClusters();

    /** The cluster of each clustered TrajectorySet, by TrajectorySet ID. */
    Map<String, Integer> getAssignments();

    /**
     * The cluster of a trajectory that was clustered (by its TrajectorySet ID), or {@link #UNKNOWN}
     * where that set was not among those clustered.
     */
    int clusterOf(String trajectorySetID);

    /**
     * The cluster a new trajectory (the whole trajectory; the Part is applied here) falls in, or
     * {@link #UNKNOWN}.
     */
    int cluster(GenericTrajectory<?> trajectory);
}
