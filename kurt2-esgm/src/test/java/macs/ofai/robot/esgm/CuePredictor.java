package macs.ofai.robot.esgm;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.clustering.ThresholdClusterer;
import macs.ofai.learning.clustering.TrajectoryClusterer;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Predicts the outcome partition of a new application from its cue trajectories alone, with what
 * was learned: the cue channels the CUE channel extraction named (for any partition), their
 * pre-application clusters over the training space, and the learned partition of each training
 * set. A set's signature is the tuple of its pre-application clusters on those channels; a new
 * set takes the partition most training sets of its signature fell into, or -1 (unknown) where no
 * training set had it. Nothing of the simulator's ground truth goes in.
 */
final class CuePredictor {
    private final List<ThresholdClusterer> clusterers = new ArrayList<>();
    private final Map<List<Integer>, Map<Integer, Integer>> votes = new HashMap<>();

    CuePredictor(ApplicationSpace training, Partitioner partitioner, ChannelExtractor cues) {
        Set<String> channels = new TreeSet<>();
        for (int p = 0; p < cues.getNumberOfPartitions(); p++) {
            channels.addAll(cues.getRelevantChannels(p));
        }
        for (ThresholdClusterer c : new TrajectoryClusterer(ComparatorFactory.getDefault(), Part.PRE,
                ClusteringThresholds.defaults()).cluster(training)) {
            if (channels.contains(c.getTrajectoryID()) && c.getNumberOfClusters() > 1) {
                clusterers.add(c);
            }
        }
        for (TrajectorySet s : training.getTrajectorySets()) {
            List<Integer> sig = new ArrayList<>();
            for (ThresholdClusterer c : clusterers) {
                sig.add(c.clusterOf(s.getID()));
            }
            votes.computeIfAbsent(sig, k -> new HashMap<>()).merge(partitioner.partitionOf(s), 1, Integer::sum);
        }
    }

    /** The cue channels (and comparators) the signature is made of. */
    List<String> signatureChannels() {
        return clusterers.stream().map(c -> c.getTrajectoryID() + "/" + c.getComparatorName()).toList();
    }

    /** The predicted partition of {@code set} from its pre-application phase, or -1. */
    int predict(TrajectorySet set) {
        List<Integer> sig = new ArrayList<>();
        for (ThresholdClusterer c : clusterers) {
            GenericTrajectory<?> t = set.getTrajectory(c.getTrajectoryID());
            sig.add(t == null ? -1 : c.cluster(t));
        }
        Map<Integer, Integer> v = votes.get(sig);
        if (v == null) {
            return -1;
        }
        return v.entrySet().stream().max(Map.Entry.<Integer, Integer>comparingByValue()
                .thenComparing(Map.Entry.comparingByKey(java.util.Comparator.reverseOrder()))).orElseThrow().getKey();
    }
}
