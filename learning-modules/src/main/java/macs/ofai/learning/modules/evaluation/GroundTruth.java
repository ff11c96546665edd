package macs.ofai.learning.modules.evaluation;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.NavigableMap;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import macs.ofai.learning.data.TrajectorySet;

/**
 * What really happened in each application, for {@link AffordanceEvaluation}: read from a
 * simulator's application log (the {@code applications.tsv} of a recording, the
 * {@code --log-applications} file of the robot program: behaviour, begin, end, result, truth, …
 * one application a line, tab-separated) or, for a real robot, from a labels file
 * ({@code <TrajectorySet ID><TAB><class>} a line; {@code #} starts a comment).
 *
 * <p>A TrajectorySet of the log's behaviour is matched by its begin of application (or, where it
 * has no markers, the milliseconds of an ID {@code ts<ms>}, as the BehaviourMonitoringModuleESGM
 * names its sets) to the logged application beginning within {@value #TOLERANCE_MILLIS} ms of it.
 */
public final class GroundTruth {
    /** The most a set's begin and the logged begin may differ, in ms. */
    public static final long TOLERANCE_MILLIS = 20;

    private static final Pattern TS = Pattern.compile("ts(\\d{1,18})");

    private final Path file;
    private final NavigableMap<Long, String> byBegin;
    private final Map<String, String> byID;

    private GroundTruth(Path file, NavigableMap<Long, String> byBegin, Map<String, String> byID) {
        this.file = file;
        this.byBegin = byBegin;
        this.byID = byID;
    }

    /**
     * The applications of {@code behaviour} in the simulator's application log {@code file}.
     *
     * @throws IOException naming the file and line of a malformed line
     */
    public static GroundTruth ofApplicationLog(Path file, String behaviour) throws IOException {
        NavigableMap<Long, String> out = new TreeMap<>();
        for (Row r : rows(file)) {
            int i = r.index();
            String[] f = r.fields();
            if (f.length < 5) {
                throw new IOException(file + " line " + (i + 1) + ": an application log line has at least 5 tab-separated "
                        + "fields (behaviour, begin, end, result, truth), this one " + f.length);
            }
            if (!f[0].equals(behaviour)) {
                continue;
            }
            try {
                out.put(Long.parseLong(f[1].strip()), f[4].strip());
            } catch (NumberFormatException e) {
                throw new IOException(file + " line " + (i + 1) + ": begin '" + f[1] + "' is not a number of ms");
            }
        }
        return new GroundTruth(file, out, Map.of());
    }

    /**
     * The labels file {@code file}: {@code <TrajectorySet ID><TAB><class>} a line.
     *
     * @throws IOException naming the file and line of a malformed line, or a set labelled twice
     */
    public static GroundTruth ofLabels(Path file) throws IOException {
        Map<String, String> out = new TreeMap<>();
        for (Row r : rows(file)) {
            int i = r.index();
            String[] f = r.fields();
            if (f.length != 2 || f[0].isBlank() || f[1].isBlank()) {
                throw new IOException(file + " line " + (i + 1) + ": expected <TrajectorySet ID><TAB><class>");
            }
            if (out.put(f[0], f[1].strip()) != null) {
                throw new IOException(file + " line " + (i + 1) + ": TrajectorySet '" + f[0] + "' is labelled twice");
            }
        }
        return new GroundTruth(file, new TreeMap<>(), out);
    }

    /** A line of a tab-separated file: its index (0 the first) and fields. */
    private record Row(int index, String[] fields) {
    }

    /** The lines of {@code file} that are neither blank nor comments ({@code #}), split at tabs. */
    private static List<Row> rows(Path file) throws IOException {
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        List<Row> out = new java.util.ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i);
            if (!line.isBlank() && !line.startsWith("#")) {
                out.add(new Row(i, line.split("\t", -1)));
            }
        }
        return out;
    }

    /** Where the labels come from. */
    public Path file() {
        return file;
    }

    /** The class of {@code set}, or null where the file says nothing of it. */
    public String classOf(TrajectorySet set) {
        if (!byID.isEmpty()) {
            return byID.get(set.getID());
        }
        if (set.hasApplicationMarkers()) {
            return near(set.getBeginOfApplication());
        }
        return classOf(set.getID());
    }

    /** The class of the set of that ID (a labels file; or an ID {@code ts<ms>} in an application log), or null. */
    public String classOf(String setID) {
        if (!byID.isEmpty()) {
            return byID.get(setID);
        }
        Matcher m = TS.matcher(setID);
        return m.matches() ? near(Long.parseLong(m.group(1))) : null;
    }

    private String near(long begin) {
        Map.Entry<Long, String> lo = byBegin.floorEntry(begin);
        Map.Entry<Long, String> hi = byBegin.ceilingEntry(begin);
        Map.Entry<Long, String> best = lo == null ? hi
                : hi == null ? lo : begin - lo.getKey() <= hi.getKey() - begin ? lo : hi;
        return best != null && Math.abs(best.getKey() - begin) <= TOLERANCE_MILLIS ? best.getValue() : null;
    }

    /** The classes the file names. */
    public SortedSet<String> classes() {
        TreeSet<String> out = new TreeSet<>(byBegin.values());
        out.addAll(byID.values());
        return out;
    }
}
