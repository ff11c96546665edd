/**
 * Clustering of trajectories (spec 5.1.1, DESIGN 5): the {@link macs.ofai.learning.clustering.Clusterer}
 * interface, single-linkage threshold clustering ({@link macs.ofai.learning.clustering.ThresholdClusterer})
 * and the {@link macs.ofai.learning.clustering.TrajectoryClusterer} that builds one Clusterer per
 * (trajectory ID, comparator) over an ApplicationSpace.
 */
package macs.ofai.learning.clustering;
