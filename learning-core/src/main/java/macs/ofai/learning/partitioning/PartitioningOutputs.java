package macs.ofai.learning.partitioning;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import java.util.stream.Collectors;

import macs.ofai.learning.clustering.ThresholdClusterer;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.internal.AtomicFiles;

/**
 * The files of spec 5.4 (DESIGN 7) for a partitioned ApplicationSpace:
 * <ul>
 * <li>{@code SetPartitions.txt}: a line per TrajectorySet in ID order,
 *     {@code <ID> TAB <partition> TAB <fulfilled DSGs, comma-separated>}; the partition is the
 *     fulfilled DSG with the fewest TrajectorySets (-1 where none is fulfilled);</li>
 * <li>{@code TrajectoryClusters.txt}: a LaTeX {@code tabular}, a column per TrajectorySet, a row per
 *     Clusterer named as in spec figure 3 ("Channel A (java.lang.Double-Area)"), "--" where a set
 *     lacks the trajectory;</li>
 * <li>{@code graph_before_sum_0.dot}: the dependency graph before summarising;
 *     {@code graph.dot}: after summarising and deleting one-way edges; {@code dsg_<n>.dot}: each
 *     DSG. Valid Graphviz; rendered to PNG where {@code dot} is installed.</li>
 * </ul>
 * Every file is replaced atomically; the temporary files a killed run left beside them are
 * removed first.
 */
public final class PartitioningOutputs {
    /** Graphs with more edges than this are written but not rendered (Graphviz would take long). */
    public static final int RENDER_EDGE_LIMIT = 5000;

    private final Consumer<String> notes;

    /** Outputs that report notes (rendering skipped, Graphviz missing) to {@code notes}. */
    public PartitioningOutputs(Consumer<String> notes) {
        this.notes = notes;
    }

    /**
     * Checks, before any work, that the outputs can be written into {@code folder}: it is (or can
     * be made) a folder, and a file can be created in it (and is removed again).
     *
     * @throws StorageException naming the folder and why not
     */
    public static void checkWritable(Path folder) throws StorageException {
        Path f = folder.toAbsolutePath().normalize();
        if (Files.exists(f) && !Files.isDirectory(f)) {
            throw new StorageException(f, "the output folder (--output) is a file, not a folder");
        }
        try {
            Files.createDirectories(f);
            Path probe = Files.createTempFile(f, ".write-check-", ".tmp");
            Files.delete(probe);
        } catch (java.nio.file.AccessDeniedException e) {
            throw new StorageException(f, "the output folder (--output) cannot be written: permission denied", e);
        } catch (java.nio.file.FileAlreadyExistsException | java.nio.file.NotDirectoryException e) {
            throw new StorageException(f, "the output folder (--output) cannot be written: " + e.getFile()
                    + " on its path is a file, not a folder", e);
        } catch (java.nio.file.FileSystemException e) {
            String why = e.getReason() != null ? e.getReason() : "the file system refused";
            throw new StorageException(f, "the output folder (--output) cannot be written: " + why
                    + (e.getFile() != null && !e.getFile().equals(f.toString()) ? " (" + e.getFile() + ")" : ""), e);
        } catch (IOException e) {
            throw new StorageException(f, "the output folder (--output) cannot be written: " + e.getMessage(), e);
        }
    }

    /**
     * Writes every file into {@code folder}.
     *
     * @param render whether to render PNGs with Graphviz's {@code dot}
     * @return the files written
     */
    public List<Path> write(Path folder, ApplicationSpace space, GraphPartitioner p, boolean render) throws IOException {
        Files.createDirectories(folder);
        removeStaleTemporaries(folder);
        // every file's text is made first, then all are written and forced together (each still
        // replaced atomically): one round of forces instead of two flushes a file, one by one
        Map<Path, AtomicFiles.Content> files = new LinkedHashMap<>();
        files.put(folder.resolve("SetPartitions.txt"), utf8(setPartitions(space, p)));
        files.put(folder.resolve("TrajectoryClusters.txt"), utf8(trajectoryClusters(space, p)));
        DependencyGraph g = p.getDependencyGraph();
        List<Path> dots = new ArrayList<>();
        dots.add(folder.resolve("graph_before_sum_0.dot"));
        files.put(dots.getLast(), utf8(dot("graph_before_sum", g.initialNodes(), g.initialEdges(), false)));
        dots.add(folder.resolve("graph.dot"));
        files.put(dots.getLast(), utf8(dot("graph", g.finalNodes(), g.finalEdges(), true)));
        for (DependencySubGraph d : p.getDependencySubGraphs()) {
            List<DependencyGraph.Edge> edges = new ArrayList<>();
            for (DependencyNode a : d.nodes()) {
                for (DependencyNode b : d.nodes()) {
                    if (!a.trajectoryID().equals(b.trajectoryID())) {
                        edges.add(new DependencyGraph.Edge(a, b));
                    }
                }
            }
            dots.add(folder.resolve("dsg_" + d.number() + ".dot"));
            files.put(dots.getLast(), utf8(dot("dsg_" + d.number(), d.nodes(), edges, true)));
        }
        AtomicFiles.writeAll(files);
        List<Path> written = new ArrayList<>(files.keySet());
        if (render) {
            written.addAll(render(dots));
        }
        return written;
    }

    /** A file's content: {@code text} in UTF-8. */
    private static AtomicFiles.Content utf8(String text) {
        byte[] bytes = text.getBytes(StandardCharsets.UTF_8);
        return out -> out.write(bytes);
    }

    /** The temporary files of this class's outputs ({@link AtomicFiles#temporarySibling}). */
    private static final java.util.regex.Pattern TEMPORARY = java.util.regex.Pattern.compile(
            "\\.(SetPartitions\\.txt|TrajectoryClusters\\.txt|(graph_before_sum_0|graph|dsg_\\d+)\\.(dot|png))"
                    + "\\.tmp-[0-9a-f]{16}");

    /** Removes the temporary files a killed run of this command left in {@code folder}. */
    private static void removeStaleTemporaries(Path folder) throws IOException {
        try (java.util.stream.Stream<Path> s = Files.list(folder)) {
            for (Path f : s.filter(f -> TEMPORARY.matcher(f.getFileName().toString()).matches()).toList()) {
                AtomicFiles.deleteTree(f);
            }
        }
    }

    /** The content of SetPartitions.txt. */
    public static String setPartitions(ApplicationSpace space, Partitioner p) {
        StringBuilder sb = new StringBuilder();
        for (TrajectorySet s : space.getTrajectorySets()) {
            List<Integer> q = p.query(s);
            sb.append(s.getID()).append('\t').append(p.partitionOf(q)).append('\t')
                    .append(q.stream().map(String::valueOf).collect(Collectors.joining(","))).append('\n');
        }
        return sb.toString();
    }

    /** The content of TrajectoryClusters.txt. */
    public static String trajectoryClusters(ApplicationSpace space, GraphPartitioner p) {
        List<String> ids = List.copyOf(space.getTrajectorySetIDs());
        StringBuilder sb = new StringBuilder();
        sb.append("\\begin{tabular}{l|").append("c".repeat(ids.size())).append("}\n");
        sb.append(' ');
        for (String id : ids) {
            sb.append(" & ").append(latex(id));
        }
        sb.append(" \\\\\n\\hline\n");
        for (ThresholdClusterer c : p.getClusterers()) {
            sb.append(latex(c.getTrajectoryID() + " (" + c.getComparatorName() + ")"));
            for (String id : ids) {
                int l = c.clusterOf(id);
                sb.append(" & ").append(l < 0 ? "--" : Integer.toString(l));
            }
            sb.append(" \\\\\n");
        }
        sb.append("\\end{tabular}\n");
        return sb.toString();
    }

    /** Escapes LaTeX's special characters. */
    static String latex(String s) {
        StringBuilder sb = new StringBuilder();
        for (char ch : s.toCharArray()) {
            switch (ch) {
                case '\\' -> sb.append("\\textbackslash{}");
                case '&', '%', '$', '#', '_', '{', '}' -> sb.append('\\').append(ch);
                case '~' -> sb.append("\\textasciitilde{}");
                case '^' -> sb.append("\\textasciicircum{}");
                default -> sb.append(ch);
            }
        }
        return sb.toString();
    }

    /**
     * A Graphviz digraph of {@code nodes} and {@code edges}; with {@code mergeBoth}, a pair of
     * opposite edges is drawn as one edge with arrows at both ends.
     */
    public static String dot(String name, List<DependencyNode> nodes, List<DependencyGraph.Edge> edges, boolean mergeBoth) {
        Map<DependencyNode, String> idOf = new LinkedHashMap<>();
        for (DependencyNode n : new TreeSet<>(nodes)) {
            idOf.put(n, "n" + idOf.size());
        }
        for (DependencyGraph.Edge e : edges) {
            idOf.computeIfAbsent(e.from(), k -> "n" + idOf.size());
            idOf.computeIfAbsent(e.to(), k -> "n" + idOf.size());
        }
        StringBuilder sb = new StringBuilder();
        sb.append("digraph ").append(quote(name)).append(" {\n");
        sb.append("  node [shape=box, fontname=\"Helvetica\"];\n");
        for (Map.Entry<DependencyNode, String> e : idOf.entrySet()) {
            sb.append("  ").append(e.getValue()).append(" [label=").append(quote(e.getKey().label())).append("];\n");
        }
        Set<String> done = new java.util.HashSet<>();
        Map<String, Boolean> present = new HashMap<>();
        for (DependencyGraph.Edge e : edges) {
            present.put(idOf.get(e.from()) + ">" + idOf.get(e.to()), true);
        }
        for (DependencyGraph.Edge e : edges) {
            String a = idOf.get(e.from());
            String b = idOf.get(e.to());
            if (mergeBoth && present.containsKey(b + ">" + a)) {
                String key = a.compareTo(b) < 0 ? a + "|" + b : b + "|" + a;
                if (done.add(key)) {
                    sb.append("  ").append(a).append(" -> ").append(b).append(" [dir=both];\n");
                }
            } else {
                sb.append("  ").append(a).append(" -> ").append(b).append(";\n");
            }
        }
        sb.append("}\n");
        return sb.toString();
    }

    /** A Graphviz double-quoted string. */
    static String quote(String s) {
        StringBuilder sb = new StringBuilder("\"");
        for (char ch : s.toCharArray()) {
            switch (ch) {
                case '"', '\\' -> sb.append('\\').append(ch);
                case '\n' -> sb.append("\\n");
                case '\r' -> { }
                default -> sb.append(ch);
            }
        }
        return sb.append('"').toString();
    }

    /** Renders each dot file to PNG with Graphviz where it is installed; returns the PNGs made. */
    private List<Path> render(List<Path> dots) throws IOException {
        List<Path> out = new ArrayList<>();
        if (!graphvizInstalled()) {
            notes.accept("Graphviz's dot is not installed: the .dot files are written but not rendered "
                    + "(install graphviz, or run dot -Tpng FILE.dot -o FILE.png)");
            return out;
        }
        for (Path d : dots) {
            long edges = Files.readAllLines(d).stream().filter(l -> l.contains("->")).count();
            if (edges > RENDER_EDGE_LIMIT) {
                notes.accept(d.getFileName() + " has " + edges + " edges: not rendered (dot -Tpng "
                        + d.getFileName() + " renders it)");
                continue;
            }
            Path png = d.resolveSibling(d.getFileName().toString().replaceFirst("\\.dot$", ".png"));
            Path tmp = AtomicFiles.temporarySibling(png, "tmp");
            try {
                Process pr = new ProcessBuilder("dot", "-Tpng", d.toString(), "-o", tmp.toString())
                        .redirectErrorStream(true).start();
                String msg = new String(pr.getInputStream().readAllBytes(), StandardCharsets.UTF_8);
                if (!pr.waitFor(120, TimeUnit.SECONDS)) {
                    pr.destroyForcibly();
                    notes.accept("dot took too long on " + d.getFileName() + ": not rendered");
                    continue;
                }
                if (pr.exitValue() != 0) {
                    throw new IOException("Graphviz's dot refused " + d + ": " + msg.strip());
                }
                AtomicFiles.commit(tmp, png, false);
                out.add(png);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new IOException("interrupted while rendering " + d, e);
            } finally {
                Files.deleteIfExists(tmp);
            }
        }
        return out;
    }

    /** Whether Graphviz's {@code dot} is on the PATH. */
    public static boolean graphvizInstalled() {
        String path = System.getenv("PATH");
        if (path == null) {
            return false;
        }
        for (String dir : path.split(java.io.File.pathSeparator)) {
            if (!dir.isEmpty() && Files.isExecutable(Path.of(dir, "dot"))) {
                return true;
            }
        }
        return false;
    }

}
