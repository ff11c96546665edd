package macs.ofai.learning.io;

import java.io.IOException;
import java.net.URL;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Collections;
import java.util.Enumeration;
import java.util.List;
import java.util.Random;
import java.util.Set;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.ApplicationSpacesModule;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.data.types.DataTypeRegistry;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.data.types.Point2dFeature;

/** Hand-built trajectories, sets and modules for the storage tests. */
public final class IoTestData {
    /** Strings that XML and file names find awkward. */
    public static final List<String> AWKWARD = List.of(
            "plain", "<tag>", "a & b", "\"quoted\" and 'single'", "]]> end of CDATA", "  leading and trailing  ",
            " ", "", "tab\there", "line\nbreak", "carriage\rreturn\r\n", "ünïcödé ✓ 日本語", "emoji 😀 pair",
            "&amp; literally", "<!-- not a comment -->", "%41%", "back\\slash/and/slash", "\u00a0nbsp\u2028");

    /**
     * IDs that must become safe folder names (valid IDs: no control characters, no two that differ
     * only in case; a reserved folder name in another case is among them).
     */
    public static final List<String> AWKWARD_IDS = List.of(
            "Action A", "a/b", "..", ".", "../escape", "%2E%2E", "100% sure", "ünïcödé ✓", "back\\slash",
            " spaced ", ".hidden", "partitioners", "EVENTCHARACTERISERS", "colon:star*?", "tab and space");

    private IoTestData() {
    }

    public static GenericTrajectory<Double> doubles(String id, long t0, int n, long seed) {
        Random r = new Random(seed);
        GenericTrajectory<Double> t = new GenericTrajectory<>(id, Double.class, n);
        long time = t0;
        for (int i = 0; i < n; i++) {
            time += 1 + r.nextInt(20);
            double v = switch (i % 7) {
                case 0 -> r.nextGaussian() * 1e3;
                case 1 -> -0.0;
                case 2 -> Double.MIN_VALUE * (1 + r.nextInt(5));
                case 3 -> r.nextDouble();
                case 4 -> (double) r.nextInt(1000);
                case 5 -> r.nextDouble() * 1e300;
                default -> Double.longBitsToDouble(r.nextLong() & 0x7FEFFFFFFFFFFFFFL);
            };
            t.addDouble(time, v);
        }
        return t;
    }

    public static <T> GenericTrajectory<T> of(String id, Class<T> type, long t0, List<T> values) {
        GenericTrajectory<T> t = new GenericTrajectory<>(id, type);
        long time = t0;
        for (T v : values) {
            time += 10;
            t.add(time, v);
        }
        return t;
    }

    /** One trajectory of every built-in data type. */
    public static List<GenericTrajectory<?>> everyType(long t0) {
        return List.of(
                doubles("Channel A", t0, 50, t0),
                of("Float channel", Float.class, t0, List.of(1.5f, -0.0f, Float.MAX_VALUE, Float.MIN_VALUE, 3.1415927f,
                        -Float.MAX_VALUE)),
                of("Integer channel", Integer.class, t0, List.of(0, -1, Integer.MAX_VALUE, Integer.MIN_VALUE)),
                of("Long channel", Long.class, t0, List.of(0L, Long.MAX_VALUE, Long.MIN_VALUE, 42L)),
                of("Boolean channel", Boolean.class, t0, List.of(true, false, true)),
                of("String channel", String.class, t0, AWKWARD),
                of("Index Channel", Index.class, t0, List.of(new Index(0), new Index(3), new Index(-7))),
                of("Action A", Action.class, t0, List.of(new Action("idle"), new Action("lift"),
                        new Action("grip & <lift> \"now\" ünï"))),
                of("Blob", ColorBlob.class, t0, List.of(new ColorBlob(120.5, 64.0, 310.0, 255, 32, 0),
                        new ColorBlob(0.1, 1e-9, 0.0, 0, 0, 0))),
                of("Feature", Point2dFeature.class, t0, List.of(new Point2dFeature(1.25, -3.5, 2.0, 0.7853981633974483),
                        new Point2dFeature(0.0, 0.0, 1.0, -3.141592653589793))));
    }

    public static TrajectorySet set(String id, List<GenericTrajectory<?>> ts, Long begin, Long end) {
        TrajectorySet s = new TrajectorySet(id);
        ts.forEach(s::add);
        if (begin != null) {
            s.setBeginOfApplication(begin);
        }
        if (end != null) {
            s.setEndOfApplication(end);
        }
        return s;
    }

    /** Several spaces, sets and trajectories with awkward IDs, and a test partitioner. */
    public static ApplicationSpacesModule sampleModule() {
        ApplicationSpacesModule m = new ApplicationSpacesModule("sample");
        ApplicationSpace a = new ApplicationSpace("Action A");
        for (int i = 0; i < 4; i++) {
            long t0 = 1000L * i;
            a.addTrajectorySet(set(String.format("ts%02d", i), everyType(t0), t0 + 20, t0 + 40));
        }
        a.addTrajectorySet(set("no markers", List.of(doubles("x", 5, 10, 1), doubles("y", 100, 10, 2)), null, null));
        a.addTrajectorySet(set("empty set", List.of(), null, null));
        a.addTrajectorySet(set("with empty trajectory",
                List.of(new GenericTrajectory<>("empty", Double.class), doubles("full", 0, 3, 9)), 1L, 2L));
        a.addPartitioner("PartitioningModule", new TestPartitioner(Part.POST, "note <&> \"x\"",
                List.of(Set.of("ts00", "ts01"), Set.of("ts02", "ts03"))));
        a.addPartitioner("second/one ..", new TestPartitioner(Part.PRE, "", List.of(Set.of("no markers"))));
        m.addApplicationSpace(a);

        int k = 0;
        for (String id : AWKWARD_IDS) {
            ApplicationSpace s = new ApplicationSpace("space " + id);
            s.addTrajectorySet(set(id, List.of(doubles(id, 0, 5, k), of("label " + id, String.class, 0,
                    List.of(id))), null, null));
            m.addApplicationSpace(s);
            k++;
        }
        ApplicationSpace weird = new ApplicationSpace("../../outside");
        for (String id : AWKWARD_IDS) {
            weird.addTrajectorySet(set(id, List.of(doubles(id + " channel", 0, 3, 3)), null, null));
        }
        m.addApplicationSpace(weird);
        return m;
    }

    /**
     * A DataTypeRegistry of the class path plus the providers named, as if they were listed in
     * META-INF/services (a class loader that adds one services file).
     */
    public static DataTypeRegistry registryWith(Path scratch, Class<?>... providers) throws IOException {
        Path services = scratch.resolve("providers.txt");
        StringBuilder sb = new StringBuilder();
        for (Class<?> c : providers) {
            sb.append(c.getName()).append('\n');
        }
        Files.writeString(services, sb);
        URL url = services.toUri().toURL();
        String name = "META-INF/services/macs.ofai.learning.data.types.DataTypeProvider";
        ClassLoader loader = new ClassLoader(IoTestData.class.getClassLoader()) {
            @Override
            public Enumeration<URL> getResources(String n) throws IOException {
                if (!n.equals(name)) {
                    return super.getResources(n);
                }
                List<URL> all = Collections.list(super.getResources(n));
                all.add(url);
                return Collections.enumeration(all);
            }
        };
        return DataTypeRegistry.load(loader);
    }

    /** Every file and folder below {@code root} with the bytes of each file, to prove nothing changed. */
    public static java.util.TreeMap<String, String> snapshot(java.nio.file.Path root) throws IOException {
        java.util.TreeMap<String, String> m = new java.util.TreeMap<>();
        try (java.util.stream.Stream<java.nio.file.Path> all = java.nio.file.Files.walk(root)) {
            for (java.nio.file.Path p : all.toList()) {
                m.put(root.relativize(p).toString(),
                        java.nio.file.Files.isRegularFile(p) ? java.nio.file.Files.readString(p) : "<dir>");
            }
        }
        return m;
    }

    /** Copies the tree {@code from} to {@code to} (files copied, not linked). */
    public static void copyTree(java.nio.file.Path from, java.nio.file.Path to) throws IOException {
        try (java.util.stream.Stream<java.nio.file.Path> s = java.nio.file.Files.walk(from)) {
            for (java.nio.file.Path p : s.toList()) {
                java.nio.file.Path t = to.resolve(from.relativize(p).toString());
                if (java.nio.file.Files.isDirectory(p)) {
                    java.nio.file.Files.createDirectories(t);
                } else {
                    java.nio.file.Files.copy(p, t);
                }
            }
        }
    }

    /** Deletes the tree {@code root}; nothing where it is absent. */
    public static void deleteTree(java.nio.file.Path root) throws IOException {
        if (!java.nio.file.Files.exists(root, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
            return;
        }
        try (java.util.stream.Stream<java.nio.file.Path> s = java.nio.file.Files.walk(root)) {
            for (java.nio.file.Path p : s.sorted(java.util.Comparator.reverseOrder()).toList()) {
                java.nio.file.Files.delete(p);
            }
        }
    }

    /** Mounts a 2 MB tmpfs at {@code at} (root and util-linux's mount); whether it could. */
    public static boolean mountSmallTmpfs(java.nio.file.Path at) throws InterruptedException {
        try {
            Process p = new ProcessBuilder("mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", at.toString())
                    .redirectErrorStream(true).start();
            p.getInputStream().readAllBytes();
            return p.waitFor(30, java.util.concurrent.TimeUnit.SECONDS) && p.exitValue() == 0;
        } catch (IOException e) {
            return false;
        }
    }

    /** Unmounts what {@link #mountSmallTmpfs} mounted. */
    public static void umount(java.nio.file.Path at) throws Exception {
        Process p = new ProcessBuilder("umount", at.toString()).redirectErrorStream(true).start();
        p.getInputStream().readAllBytes();
        if (!p.waitFor(30, java.util.concurrent.TimeUnit.SECONDS) || p.exitValue() != 0) {
            throw new IOException("umount " + at + " failed");
        }
    }
}
