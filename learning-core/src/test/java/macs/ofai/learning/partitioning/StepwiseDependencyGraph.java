package macs.ofai.learning.partitioning;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeSet;

import macs.ofai.learning.clustering.Clusterer;

/**
 * A literal, slow implementation of spec 5.1.2–5.1.5 as DESIGN 6 reads it — nodes, rule-3 edges
 * tested on every TrajectorySet, summarising until nothing changes, deletion of one-way edges,
 * components — used only to check {@link DependencyGraph}'s closed form.
 */
final class StepwiseDependencyGraph {
    private final List<Clusterer> clusterers = new ArrayList<>();
    private final List<String> sets;

    record Node(int clusterer, SortedSet<Integer> clusters) { }

    StepwiseDependencyGraph(List<? extends Clusterer> all, List<String> sets) {
        for (Clusterer c : all) {
            if (c.getNumberOfClusters() > 1) {
                clusterers.add(c);
            }
        }
        this.sets = sets;
    }

    private boolean in(Node n, String set) {
        int l = clusterers.get(n.clusterer()).clusterOf(set);
        return l >= 0 && n.clusters().contains(l);
    }

    private String id(Node n) {
        return clusterers.get(n.clusterer()).getTrajectoryID();
    }

    /** Rule 3, tested on every set; a set lacking a's trajectory falls outside a's clusters. */
    private boolean edge(Node a, Node b) {
        if (id(a).equals(id(b))) {
            return false;
        }
        boolean some = false;
        for (String x : sets) {
            if (in(b, x)) {
                if (!in(a, x)) {
                    return false;
                }
                some = true;
            }
        }
        return some;
    }

    /** The DSGs with their extensions (unfiltered but for MinimumSupport and action channels). */
    List<DependencySubGraph> subGraphs(int minimumSupport, Set<String> actionRelated) {
        Set<Node> nodes = new LinkedHashSet<>();
        for (int k = 0; k < clusterers.size(); k++) {
            for (int c = 0; c < clusterers.get(k).getNumberOfClusters(); c++) {
                nodes.add(new Node(k, new TreeSet<>(Set.of(c))));
            }
        }
        Map<Node, Set<Node>> out = new LinkedHashMap<>();
        for (Node a : nodes) {
            out.put(a, new LinkedHashSet<>());
            for (Node b : nodes) {
                if (edge(a, b)) {
                    out.get(a).add(b);
                }
            }
        }
        Set<List<Node>> dropped = new HashSet<>(); // (parent, summary) pairs that failed
        boolean changed = true;
        while (changed) {
            changed = false;
            for (Node a : new ArrayList<>(nodes)) {
                Map<Integer, TreeSet<Integer>> byClusterer = new HashMap<>();
                Map<Integer, Integer> count = new HashMap<>();
                for (Node b : out.get(a)) {
                    byClusterer.computeIfAbsent(b.clusterer(), k -> new TreeSet<>()).addAll(b.clusters());
                    count.merge(b.clusterer(), 1, Integer::sum);
                }
                for (Map.Entry<Integer, TreeSet<Integer>> e : byClusterer.entrySet()) {
                    if (count.get(e.getKey()) < 2) {
                        continue;
                    }
                    Node sum = new Node(e.getKey(), e.getValue());
                    if (nodes.contains(sum) || dropped.contains(List.of(a, sum))) {
                        continue;
                    }
                    if (edge(sum, a)) {
                        nodes.add(sum);
                        out.put(sum, new LinkedHashSet<>());
                        for (Node o : nodes) {
                            if (edge(sum, o)) {
                                out.get(sum).add(o);
                            }
                            if (edge(o, sum)) {
                                out.get(o).add(sum);
                            }
                        }
                        changed = true;
                    } else {
                        dropped.add(List.of(a, sum));
                    }
                }
            }
        }
        // delete edges without their reverse; components
        Map<Node, Set<Node>> both = new HashMap<>();
        for (Node a : nodes) {
            both.put(a, new HashSet<>());
        }
        for (Node a : nodes) {
            for (Node b : out.get(a)) {
                if (out.get(b).contains(a)) {
                    both.get(a).add(b);
                }
            }
        }
        Set<Node> seen = new HashSet<>();
        List<DependencySubGraph> found = new ArrayList<>();
        for (Node start : nodes) {
            if (!seen.add(start)) {
                continue;
            }
            List<Node> comp = new ArrayList<>();
            ArrayDeque<Node> queue = new ArrayDeque<>(List.of(start));
            while (!queue.isEmpty()) {
                Node n = queue.poll();
                comp.add(n);
                for (Node m : both.get(n)) {
                    if (seen.add(m)) {
                        queue.add(m);
                    }
                }
            }
            if (comp.size() < 2) {
                continue;
            }
            TreeSet<String> ext = new TreeSet<>();
            for (String x : sets) {
                if (in(comp.get(0), x)) {
                    ext.add(x);
                }
            }
            List<DependencyNode> dn = new ArrayList<>();
            for (Node n : comp) {
                Clusterer c = clusterers.get(n.clusterer());
                dn.add(new DependencyNode(c.getTrajectoryID(), c.getComparatorName(), n.clusters()));
            }
            if (ext.size() < minimumSupport) {
                continue;
            }
            if (!actionRelated.isEmpty() && dn.stream().noneMatch(x -> actionRelated.contains(x.trajectoryID()))) {
                continue;
            }
            found.add(new DependencySubGraph(-1, dn, ext));
        }
        return found;
    }

    /** Every node's extension in a component, to check they agree. */
    Map<DependencyNode, SortedSet<String>> extensions(DependencySubGraph d) {
        Map<DependencyNode, SortedSet<String>> m = new LinkedHashMap<>();
        for (DependencyNode n : d.nodes()) {
            int k = -1;
            for (int i = 0; i < clusterers.size(); i++) {
                if (clusterers.get(i).getTrajectoryID().equals(n.trajectoryID())
                        && clusterers.get(i).getComparatorName().equals(n.comparatorName())) {
                    k = i;
                }
            }
            Node node = new Node(k, n.clusters());
            TreeSet<String> ext = new TreeSet<>();
            for (String x : sets) {
                if (in(node, x)) {
                    ext.add(x);
                }
            }
            m.put(n, ext);
        }
        return m;
    }
}
