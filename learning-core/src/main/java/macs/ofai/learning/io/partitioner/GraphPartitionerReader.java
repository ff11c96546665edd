package macs.ofai.learning.io.partitioner;

import java.time.Instant;
import java.time.format.DateTimeParseException;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.clustering.ClusteringThresholds;
import macs.ofai.learning.clustering.ThresholdClusterer;
import macs.ofai.learning.comparison.Comparator;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.IdentifierException;
import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.data.PlainNumbers;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;
import macs.ofai.learning.partitioning.DependencyNode;
import macs.ofai.learning.partitioning.DependencySubGraph;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Restores a {@link GraphPartitioner} written by {@link GraphPartitionerWriter}, taking the
 * Clusterers' member trajectories from the ApplicationSpace it is read into. Every reference is
 * checked: a set or trajectory the space lacks, a comparator that is not registered, a label out
 * of order, a DSG whose nodes disagree on their extension, a threshold outside [0, 1], a negative
 * count, a DSG that no partitioning makes (two nodes of one Clusterer, one channel only, fewer sets
 * than MinimumSupport) — each an error naming file and line.
 */
public final class GraphPartitionerReader implements PartitionerReader {

    @Override
    public Set<Class<? extends Partitioner>> getHandledClasses() {
        return Set.of(GraphPartitioner.class);
    }

    /** The settings a GraphPartitioner is made with, as stored. */
    private record Settings(Part part, int minimumSupport, Set<String> actionRelated, Set<String> packages,
            ClusteringThresholds thresholds) {
    }

    @Override
    public Partitioner read(String className, XmlInput in, ApplicationSpace space) throws StorageException {
        Settings settings = readSettings(in);
        GraphPartitioner.Provenance provenance = readProvenance(in);
        List<String> sets = readSets(in, space);
        GraphPartitioner g;
        try {
            g = new GraphPartitioner(settings.part(), settings.thresholds(), settings.actionRelated(),
                    settings.minimumSupport(), settings.packages());
        } catch (IllegalArgumentException e) {
            throw in.error(e.getMessage());
        }
        ComparatorFactory comparators = settings.packages().isEmpty() ? ComparatorFactory.getDefault()
                : new ComparatorFactory(GraphPartitionerReader.class.getClassLoader(), settings.packages());
        if (provenance != null && provenance.trajectorySets() < sets.size()) {
            throw in.error("<Provenance> counts " + provenance.trajectorySets() + " TrajectorySets, but "
                    + sets.size() + " are clustered");
        }
        List<ThresholdClusterer> clusterers = readClusterers(in, space, sets, settings.part(), comparators);
        List<Integer> dsgLines = new ArrayList<>();
        List<DependencySubGraph> dsgs = readDsgs(in, clusterers, dsgLines);
        in.requireEnd();
        try {
            g.restore(clusterers, dsgs, provenance);
        } catch (GraphPartitioner.DsgFault e) {
            // the line of the DSG at fault
            int line = e.index() < dsgLines.size() ? dsgLines.get(e.index()) : in.line();
            throw new StorageException(in.file(), line, e.getMessage(), e);
        } catch (IllegalArgumentException e) {
            throw new StorageException(in.file(), in.line(), e.getMessage(), e);
        }
        return g;
    }

    /** Reads {@code <Part>}, {@code <MinimumSupport>}, the channel and package lists and the thresholds. */
    private static Settings readSettings(XmlInput in) throws StorageException {
        in.requireChild("Part");
        Part part;
        try {
            part = Part.parse(in.text(), "Part");
        } catch (IllegalArgumentException e) {
            throw in.error(e.getMessage());
        }
        in.requireChild("MinimumSupport");
        int minimumSupport = in.intText();
        in.requireChild("ActionRelatedChannels");
        Set<String> actionRelated = new TreeSet<>();
        while (in.nextChild()) {
            expect(in, "Channel");
            try {
                actionRelated.add(Identifiers.check("<Channel>", in.text()));
            } catch (IdentifierException e) {
                throw in.error(e.getMessage());
            }
        }
        in.requireChild("ComparatorPackages");
        Set<String> packages = new TreeSet<>();
        while (in.nextChild()) {
            expect(in, "Package");
            packages.add(in.text().strip());
        }
        return new Settings(part, minimumSupport, actionRelated, packages, ThresholdsXml.read(in));
    }

    /** Reads the optional {@code <Provenance>}; leaves the reader on {@code <Sets>}. */
    private static GraphPartitioner.Provenance readProvenance(XmlInput in) throws StorageException {
        if (!in.nextChild()) {
            throw in.error("missing <Sets>");
        }
        if (!in.name().equals("Provenance")) {
            expect(in, "Sets");
            return null;
        }
        GraphPartitioner.Provenance provenance;
        try {
            int count = PlainNumbers.parseInt(in.attribute("sets"));
            if (count < 0) {
                throw in.error("<Provenance> sets=\"" + count + "\" is negative");
            }
            provenance = new GraphPartitioner.Provenance(Identifiers.check("<Provenance> space", in.attribute("space")),
                    count, Instant.parse(in.attribute("created").strip()));
        } catch (NumberFormatException | DateTimeParseException | IdentifierException e) {
            throw in.error("bad <Provenance>: " + e.getMessage());
        }
        in.requireEnd();
        in.requireChild("Sets");
        return provenance;
    }

    /** Reads the {@code <Set>} IDs (the reader is on {@code <Sets>}): each in the space, strictly ascending. */
    private static List<String> readSets(XmlInput in, ApplicationSpace space) throws StorageException {
        List<String> sets = new ArrayList<>();
        while (in.nextChild()) {
            expect(in, "Set");
            String id = in.text();
            if (space.getTrajectorySet(id) == null) {
                throw in.error("TrajectorySet '" + id + "' is not in ApplicationSpace '" + space.getID() + "'");
            }
            if (!sets.isEmpty() && sets.get(sets.size() - 1).compareTo(id) >= 0) {
                throw in.error("<Set> IDs are not strictly ascending at '" + id + "'");
            }
            sets.add(id);
        }
        return sets;
    }

    /** Reads {@code <Clusterers>}: each restored over the space's member trajectories. */
    private static List<ThresholdClusterer> readClusterers(XmlInput in, ApplicationSpace space, List<String> sets,
            Part part, ComparatorFactory comparators) throws StorageException {
        in.requireChild("Clusterers");
        List<ThresholdClusterer> clusterers = new ArrayList<>();
        while (in.nextChild()) {
            expect(in, "Clusterer");
            clusterers.add(readClusterer(in, space, sets, part, comparators));
        }
        return clusterers;
    }

    private static ThresholdClusterer readClusterer(XmlInput in, ApplicationSpace space, List<String> sets, Part part,
            ComparatorFactory comparators) throws StorageException {
        String trajectory = in.attribute("trajectory");
        String comparatorName = in.attribute("comparator");
        double threshold = in.parseDouble(in.attribute("threshold"), "threshold");
        Comparator<?> comparator = comparators.forName(comparatorName).orElseThrow(() ->
                in.error("no comparator named '" + comparatorName + "' is registered"));
        String[] tokens = in.text().strip().split("\\s+");
        if (tokens.length != sets.size() || sets.isEmpty()) {
            throw in.error("Clusterer " + trajectory + " (" + comparatorName + ") has " + tokens.length
                    + " labels for " + sets.size() + " sets");
        }
        List<String> ids = new ArrayList<>();
        List<GenericTrajectory<?>> members = new ArrayList<>();
        List<Integer> labels = new ArrayList<>();
        for (int i = 0; i < tokens.length; i++) {
            int label;
            try {
                label = PlainNumbers.parseInt(tokens[i]);
            } catch (NumberFormatException e) {
                throw in.error("Clusterer " + trajectory + ": label '" + tokens[i] + "' is not an integer");
            }
            if (label == ThresholdClusterer.UNKNOWN) {
                continue;
            }
            if (label < 0) {
                throw in.error("Clusterer " + trajectory + ": label " + label + " is neither a cluster (0, 1, …)"
                        + " nor " + ThresholdClusterer.UNKNOWN + " (no such trajectory)");
            }
            TrajectorySet s = space.getTrajectorySet(sets.get(i));
            GenericTrajectory<?> t = s.trajectory(trajectory);
            if (t == null || t.getType() != comparator.getType()) {
                throw in.error("Clusterer " + trajectory + " (" + comparatorName + "): TrajectorySet '"
                        + sets.get(i) + "' has no such trajectory of " + comparator.getType().getName());
            }
            ids.add(sets.get(i));
            members.add(t);
            labels.add(label);
        }
        try {
            return ThresholdClusterer.restore(trajectory, comparator, part, threshold, ids, members,
                    labels.stream().mapToInt(Integer::intValue).toArray());
        } catch (IllegalArgumentException e) {
            throw in.error(e.getMessage());
        }
    }

    /**
     * Reads {@code <DSGs>}: numbered in order, every node's extension the same; adds the line of
     * each DSG's end to {@code lines}.
     */
    private static List<DependencySubGraph> readDsgs(XmlInput in, List<ThresholdClusterer> clusterers,
            List<Integer> lines) throws StorageException {
        in.requireChild("DSGs");
        List<DependencySubGraph> dsgs = new ArrayList<>();
        while (in.nextChild()) {
            expect(in, "DSG");
            int number = intAttribute(in, "number");
            if (number != dsgs.size()) {
                throw in.error("DSG number " + number + " where " + dsgs.size() + " was expected");
            }
            dsgs.add(readDsg(in, number, clusterers));
            lines.add(in.line());
        }
        return dsgs;
    }

    private static DependencySubGraph readDsg(XmlInput in, int number, List<ThresholdClusterer> clusterers)
            throws StorageException {
        List<DependencyNode> nodes = new ArrayList<>();
        Set<String> extension = null;
        while (in.nextChild()) {
            expect(in, "Node");
            String trajectory = in.attribute("trajectory");
            String comparatorName = in.attribute("comparator");
            TreeSet<Integer> cs = new TreeSet<>();
            for (String tok : in.text().strip().split("\\s+")) {
                int cluster;
                try {
                    cluster = PlainNumbers.parseInt(tok);
                } catch (NumberFormatException e) {
                    throw in.error("DSG " + number + ": cluster '" + tok + "' is not an integer");
                }
                if (cluster < 0) {
                    throw in.error("DSG " + number + ": cluster " + cluster + " is negative");
                }
                cs.add(cluster);
            }
            DependencyNode node = new DependencyNode(trajectory, comparatorName, cs);
            ThresholdClusterer c = clusterers.stream().filter(x -> x.getTrajectoryID().equals(trajectory)
                    && x.getComparatorName().equals(comparatorName)).findFirst().orElseThrow(() ->
                    in.error("DSG " + number + " names Clusterer " + trajectory + " (" + comparatorName
                            + ") which is not stored"));
            Set<String> ext = new LinkedHashSet<>();
            c.getAssignments().forEach((set, label) -> {
                if (cs.contains(label)) {
                    ext.add(set);
                }
            });
            if (extension == null) {
                extension = ext;
            } else if (!extension.equals(ext)) {
                throw in.error("DSG " + number + ": node " + node + " describes other TrajectorySets than the first node");
            }
            nodes.add(node);
        }
        if (nodes.size() < 2 || extension == null) {
            throw in.error("DSG " + number + " has fewer than two nodes");
        }
        DependencySubGraph dsg = new DependencySubGraph(number, nodes, new TreeSet<>(extension));
        if (dsg.nodes().size() != nodes.size()) {
            throw in.error("DSG " + number + " names one node twice");
        }
        return dsg;
    }

    private static int intAttribute(XmlInput in, String name) throws StorageException {
        String v = in.attribute(name);
        try {
            return PlainNumbers.parseInt(v);
        } catch (NumberFormatException e) {
            throw in.error("<" + in.name() + "> attribute " + name + " is not an integer: '" + v + "'");
        }
    }

    private static void expect(XmlInput in, String name) throws StorageException {
        if (!in.name().equals(name)) {
            throw in.error("expected <" + name + ">, found <" + in.name() + ">");
        }
    }
}
