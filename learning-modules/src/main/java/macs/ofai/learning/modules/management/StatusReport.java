package macs.ofai.learning.modules.management;

import java.nio.file.Path;
import java.rmi.NotBoundException;
import java.rmi.Remote;
import java.rmi.RemoteException;
import java.time.Instant;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;

import macs.ofai.learning.modules.repository.AffordanceEvent;
import macs.ofai.learning.modules.repository.AffordanceWords;
import macs.ofai.learning.modules.repository.BehaviourAffordances;
import macs.ofai.learning.modules.repository.DoubtfulDsg;
import macs.ofai.learning.modules.repository.RepositoryStatus;
import macs.ofai.learning.modules.EventCharacterisationModule;
import macs.ofai.learning.modules.RelevantSensorChannelExtractionModule;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.learning.modules.rmi.ApplicationSpaceStatus;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.learning.modules.rmi.BehaviourMonitoringModule;
import macs.ofai.learning.modules.rmi.ControlModule;

/**
 * What {@code bin/architecture status} reports: every module of a deployment asked over RMI (its
 * ID, type, endpoint, up or down, the supervisor's process ID and restarts), every ApplicationSpace
 * of its ApplicationSpacesModules (TrajectorySets; the Partitioners, ChannelExtractors and
 * EventCharacterisers learned, what and when) and the affordances of its repositories. The JSON
 * form is documented in learning-modules/README.md ("status --json") and kept stable: fields are
 * only ever added.
 */
final class StatusReport {

    /** The version of the JSON form; grows when fields are added. */
    static final int FORMAT = 1;

    private StatusReport() {
    }

    /** Asks every module of {@code d} (and reads {@code state}, the supervisor's, if it runs) into the JSON form. */
    static Map<String, Object> collect(Deployment d, SupervisorState state) {
        Map<String, Object> out = new LinkedHashMap<>();
        out.put("format", (long) FORMAT);
        out.put("time", Instant.now().toString());
        Map<String, Object> dep = new LinkedHashMap<>();
        dep.put("name", d.name());
        dep.put("file", d.file().toAbsolutePath().toString());
        dep.put("registry", d.registry().toString());
        boolean running = state != null && state.alive();
        dep.put("supervisor", running ? state.pid() : null);
        out.put("deployment", dep);
        Map<String, SupervisorState.Child> processes = new LinkedHashMap<>();
        if (running) {
            state.children().forEach(c -> processes.put(c.id(), c));
        }
        Map<RmiEndpoints.RegistryAddress, Set<String>> bound = new java.util.HashMap<>();
        List<Object> modules = new ArrayList<>();
        List<Object> spaces = new ArrayList<>();
        List<Object> repositories = new ArrayList<>();
        for (Deployment.Process p : d.processes()) {
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("id", p.id());
            SupervisorState.Child proc = processes.get(p.id());
            if (p instanceof Deployment.Module mod) {
                m.put("type", mod.config().type());
                m.put("endpoint", d.urlOf(p.id()).toString());
                m.put("host", p.host());
                boolean up = bound.computeIfAbsent(d.registryOf(mod), StatusReport::bound).contains(p.id());
                m.put("state", up ? "up" : "down");
                if (up) {
                    ask(d, mod, m, spaces, repositories);
                }
            } else {
                Deployment.Program pr = (Deployment.Program) p;
                m.put("type", "program " + pr.main());
                m.put("endpoint", pr.ready() != null && pr.ready().startsWith("port:") ? pr.ready() : null);
                m.put("host", p.host());
                boolean alive = proc != null && proc.alive();
                if (proc == null && pr.ready() != null && pr.ready().startsWith("port:")) {
                    // not supervised here (another host's program, or up of another shell): its port tells
                    String address = p.host() == null ? "127.0.0.1" : d.hosts().getOrDefault(p.host(), "127.0.0.1");
                    alive = listens(address, Integer.parseInt(pr.ready().substring(5)));
                    m.put("endpoint", address + ":" + pr.ready().substring(5));
                }
                m.put("state", alive ? "up" : proc != null && "finished".equals(proc.state()) ? "finished" : "down");
                int at = pr.args().indexOf("--log-applications");
                if (at >= 0 && at + 1 < pr.args().size()) {
                    Path base = d.file().toAbsolutePath().getParent();
                    m.put("applicationLog", applicationLog(base.resolve(pr.args().get(at + 1)).normalize()));
                }
            }
            m.put("pid", proc == null ? null : proc.pid());
            m.put("restarts", proc == null ? 0L : proc.restarts());
            m.put("supervised", proc == null ? null : proc.state());
            modules.add(m);
        }
        out.put("modules", modules);
        out.put("applicationSpaces", spaces);
        out.put("repositories", repositories);
        return out;
    }

    /**
     * What a robot program's application log ({@code --log-applications FILE}: behaviour, begin, end,
     * result, truth, x, y, heading, 20 cm cell a line) says of the exploration: the applications by
     * behaviour, the cells they began in, the fullest cell and its share (the coverage).
     */
    static Map<String, Object> applicationLog(Path file) {
        Map<String, Object> x = new LinkedHashMap<>();
        x.put("file", file.toString());
        Map<String, Map<String, Long>> cells = new java.util.TreeMap<>();
        long n = 0;
        try (java.util.stream.Stream<String> lines = java.nio.file.Files.lines(file)) {
            for (String line : (Iterable<String>) lines::iterator) {
                String[] f = line.split("\t", -1);
                if (f.length < 9 || line.startsWith("#")) {
                    continue;
                }
                n++;
                cells.computeIfAbsent(f[0], k -> new java.util.TreeMap<>()).merge(f[8], 1L, Long::sum);
            }
        } catch (java.io.IOException | java.io.UncheckedIOException e) {
            x.put("error", e.getMessage() == null ? e.toString() : e.getMessage());
            return x;
        }
        x.put("applications", n);
        Map<String, Object> behaviours = new LinkedHashMap<>();
        cells.forEach((behaviour, c) -> {
            long total = c.values().stream().mapToLong(Long::longValue).sum();
            var fullest = c.entrySet().stream().max(Map.Entry.comparingByValue()).orElseThrow();
            Map<String, Object> bm = new LinkedHashMap<>();
            bm.put("applications", total);
            bm.put("cells", (long) c.size());
            bm.put("fullestCell", fullest.getKey());
            bm.put("fullestShare", (double) fullest.getValue() / total);
            behaviours.put(behaviour, bm);
        });
        x.put("behaviours", behaviours);
        return x;
    }

    /** The names bound in the registry at {@code a}, none where it does not answer. */
    private static Set<String> bound(RmiEndpoints.RegistryAddress a) {
        try {
            if (!RmiEndpoints.registryAnswers(a, 1000)) {
                return Set.of();
            }
            return Set.of(RmiEndpoints.registryAt(a).list());
        } catch (RemoteException e) {
            return Set.of();
        }
    }

    private static void ask(Deployment d, Deployment.Module mod, Map<String, Object> m, List<Object> spaces,
            List<Object> repositories) {
        Remote r;
        try {
            r = d.urlOf(mod.id()).lookup();
        } catch (RemoteException | NotBoundException e) {
            m.put("state", "down");
            m.put("error", e.toString());
            return;
        }
        try {
            if (r instanceof ControlModule c) {
                m.put("running", c.isRunning());
                m.put("invocations", c.getNumberOfInvocations());
                m.put("lastError", c.getLastError());
                if (r instanceof BehaviourMonitoringModule b) {
                    m.put("monitoring", b.isMonitoring());
                }
            }
            if (r instanceof ApplicationSpacesModuleInterface a) {
                m.put("applicationSpacesModule", a.getID());
                for (String id : a.getApplicationSpaceIDs()) {
                    ApplicationSpaceStatus s = a.getStatus(id);
                    if (s != null) {
                        spaces.add(space(mod.id(), s));
                    }
                }
            }
            if (r instanceof AffordanceRepresentationRepositoryInterface rep) {
                Map<String, Object> x = new LinkedHashMap<>();
                x.put("module", mod.id());
                RepositoryStatus rs = rep.getRepositoryStatus();
                x.put("database", rs.database());
                x.put("schemaVersion", (long) rs.schemaVersion());
                x.put("revision", rs.revision());
                x.put("affordances", (long) rs.affordances());
                x.put("runs", (long) rs.runs());
                x.put("usageReports", rs.usageReports());
                List<Object> doubtful = new ArrayList<>();
                for (DoubtfulDsg dd : rs.doubtful()) {
                    Map<String, Object> dm = new LinkedHashMap<>();
                    dm.put("behaviour", dd.behaviour());
                    dm.put("partitioner", dd.partitioner());
                    dm.put("run", dd.runID());
                    dm.put("dsg", (long) dd.dsg());
                    dm.put("uses", (long) dd.uses());
                    dm.put("failures", (long) dd.failures());
                    dm.put("marked", Instant.ofEpochMilli(dd.markedAtMillis()).toString());
                    doubtful.add(dm);
                }
                x.put("doubtful", doubtful);
                List<Object> behaviours = new ArrayList<>();
                for (String b : rep.getBehaviours()) {
                    Map<String, Object> bm = new LinkedHashMap<>();
                    bm.put("behaviour", b);
                    bm.put("affordances", (long) rep.getAffordances(b).size());
                    BehaviourAffordances entry = rep.getBehaviourAffordances(b);
                    List<Object> events = new ArrayList<>();
                    if (entry != null) {
                        // what the current run was made from: status --until compares it with the space's round
                        bm.put("partitioner", entry.partitioner());
                        bm.put("trajectorySets", (long) entry.trajectorySets());
                        bm.put("characterisers", List.copyOf(new java.util.TreeSet<>(entry.characterisers().keySet())));
                        bm.put("learned", Instant.ofEpochMilli(entry.learnedAtMillis()).toString());
                        for (AffordanceEvent e : entry.events()) {
                            Map<String, Object> em = new LinkedHashMap<>();
                            em.put("event", e.id());
                            em.put("kind", e.kind().name());
                            em.put("partition", (long) e.partition());
                            em.put("support", (long) e.support());
                            em.put("description", AffordanceWords.describe(entry, e));
                            events.add(em);
                        }
                    }
                    bm.put("events", events);
                    behaviours.add(bm);
                }
                x.put("behaviours", behaviours);
                repositories.add(x);
            }
        } catch (RemoteException | RuntimeException e) {
            m.put("error", e.toString());
        }
    }

    private static Map<String, Object> space(String module, ApplicationSpaceStatus s) {
        Map<String, Object> x = new LinkedHashMap<>();
        x.put("module", module);
        x.put("space", s.applicationSpaceID());
        x.put("trajectorySets", (long) s.trajectorySets());
        x.put("adds", s.trajectorySetAdds());
        List<Object> partitioners = new ArrayList<>();
        List<Object> extractors = new ArrayList<>();
        List<Object> characterisers = new ArrayList<>();
        for (ApplicationSpaceStatus.Learned l : s.learned()) {
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("name", l.name());
            o.put("class", l.className());
            o.put("revision", l.revision());
            o.put("learned", l.learned() == null ? null : l.learned().toString());
            switch (l.kind()) {
                case PARTITIONER -> {
                    o.put("dsgs", (long) l.partitions());
                    o.put("sets", l.sets() < 0 ? null : (long) l.sets());
                    partitioners.add(o);
                }
                case CHANNEL_EXTRACTOR -> {
                    o.put("partitions", (long) l.partitions());
                    o.put("channels", List.copyOf(new java.util.TreeSet<>(l.channels())));
                    extractors.add(o);
                }
                case EVENT_CHARACTERISER -> {
                    o.put("partitions", (long) l.partitions());
                    o.put("channels", List.copyOf(new java.util.TreeSet<>(l.channels())));
                    o.put("accuracy", l.accuracy());
                    characterisers.add(o);
                }
            }
        }
        x.put("partitioners", partitioners);
        x.put("channelExtractors", extractors);
        x.put("eventCharacterisers", characterisers);
        return x;
    }

    private static final DateTimeFormatter TIME = DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm:ss")
            .withZone(ZoneId.systemDefault());

    /** The report as a table and lines, for a terminal. */
    @SuppressWarnings("unchecked")
    static String text(Map<String, Object> r) {
        StringBuilder b = new StringBuilder();
        Map<String, Object> dep = (Map<String, Object>) r.get("deployment");
        b.append("deployment ").append(dep.get("name")).append(" (").append(dep.get("file")).append("), registry ")
                .append(dep.get("registry")).append(dep.get("supervisor") == null ? ", not supervised here\n"
                        : ", supervised by process " + dep.get("supervisor") + "\n");
        List<String[]> rows = new ArrayList<>();
        rows.add(new String[] {"ID", "type", "endpoint", "state", "pid", "restarts", "note"});
        for (Object o : (List<Object>) r.get("modules")) {
            Map<String, Object> m = (Map<String, Object>) o;
            String type = String.valueOf(m.get("type"));
            type = type.substring(type.lastIndexOf('.') + 1);
            String note = m.get("error") != null ? String.valueOf(m.get("error"))
                    : m.get("lastError") != null ? "last error: " + m.get("lastError")
                    : m.get("invocations") != null ? m.get("invocations") + " invocations" : "";
            rows.add(new String[] {str(m.get("id")), type, str(m.get("endpoint")), str(m.get("state")),
                str(m.get("pid")), str(m.get("restarts")), note});
        }
        table(rows, b);
        for (Object o : (List<Object>) r.get("modules")) {
            Map<String, Object> log = (Map<String, Object>) ((Map<String, Object>) o).get("applicationLog");
            if (log == null) {
                continue;
            }
            b.append("application log of ").append(((Map<String, Object>) o).get("id")).append(" (").append(log.get("file"))
                    .append("): ");
            if (log.get("error") != null) {
                b.append(log.get("error")).append('\n');
                continue;
            }
            b.append(log.get("applications")).append(" applications; coverage (20 cm cells they began in, the fullest"
                    + " cell's share):");
            for (var e : ((Map<String, Object>) log.get("behaviours")).entrySet()) {
                Map<String, Object> bm = (Map<String, Object>) e.getValue();
                b.append(String.format(Locale.ROOT, " %s %d in %d cells, %s %.1f %%;", e.getKey(), (Long) bm.get("applications"),
                        (Long) bm.get("cells"), bm.get("fullestCell"), 100 * (Double) bm.get("fullestShare")));
            }
            b.append('\n');
        }
        for (Object o : (List<Object>) r.get("applicationSpaces")) {
            Map<String, Object> s = (Map<String, Object>) o;
            b.append("\nApplicationSpace '").append(s.get("space")).append("' (").append(s.get("module")).append("): ")
                    .append(s.get("trajectorySets")).append(" TrajectorySets\n");
            for (Object p : (List<Object>) s.get("partitioners")) {
                Map<String, Object> x = (Map<String, Object>) p;
                b.append("  Partitioner ").append(x.get("name")).append(": ").append(plural((Long) x.get("dsgs"), "DSG"))
                        .append(x.get("sets") == null ? "" : " from " + x.get("sets") + " TrajectorySets")
                        .append(when(x)).append('\n');
            }
            for (Object p : (List<Object>) s.get("channelExtractors")) {
                Map<String, Object> x = (Map<String, Object>) p;
                b.append("  ChannelExtractor ").append(x.get("name")).append(": channels ").append(x.get("channels"))
                        .append(when(x)).append('\n');
            }
            for (Object p : (List<Object>) s.get("eventCharacterisers")) {
                Map<String, Object> x = (Map<String, Object>) p;
                b.append("  EventCharacteriser ").append(x.get("name")).append(": ")
                        .append(plural((Long) x.get("partitions"), "partition")).append(" on ").append(x.get("channels"))
                        .append(x.get("accuracy") == null ? ""
                                : String.format(Locale.ROOT, ", accuracy %.2f", (Double) x.get("accuracy")))
                        .append(when(x)).append('\n');
            }
        }
        for (Object o : (List<Object>) r.get("repositories")) {
            Map<String, Object> x = (Map<String, Object>) o;
            b.append("\nRepository ").append(x.get("module")).append(" (").append(x.get("database")).append(", ")
                    .append(x.get("usageReports")).append(" usage reports):");
            List<Object> bs = (List<Object>) x.get("behaviours");
            if (bs.isEmpty()) {
                b.append(" no affordances yet");
            }
            for (Object y : bs) {
                Map<String, Object> bm = (Map<String, Object>) y;
                b.append("\n  behaviour '").append(bm.get("behaviour")).append("': ")
                        .append(plural((Long) bm.get("affordances"), "affordance"));
                for (Object ev : (List<Object>) bm.getOrDefault("events", List.of())) {
                    Map<String, Object> em = (Map<String, Object>) ev;
                    String words = (String) em.get("description");
                    b.append("\n    ").append(em.get("kind").equals("CUE") ? "cue " : "outcome ").append(em.get("partition"))
                            .append(" (").append(em.get("support")).append(" sets)")
                            .append(words.isEmpty() ? "" : ": " + words);
                }
            }
            for (Object y : (List<Object>) x.get("doubtful")) {
                Map<String, Object> dm = (Map<String, Object>) y;
                b.append("\n  doubtful: DSG ").append(dm.get("dsg")).append(" of '").append(dm.get("behaviour"))
                        .append("' (run ").append(dm.get("run")).append("): ").append(dm.get("failures")).append(" of ")
                        .append(dm.get("uses")).append(" predictions failed; re-partitioning is due");
            }
            b.append('\n');
        }
        return b.toString();
    }

    /**
     * Whether {@code spaceID} has been through a whole learning round (what {@code status --until}
     * waits for): the space holds a partitioner; at least as many channel extractors and as many
     * event characterisers stored since that partitioner as the deployment has
     * RelevantSensorChannelExtractionModules and EventCharacterisationModules; and the repository's
     * current run of the behaviour was made from that partitioner's sets (as many) with every one
     * of those characterisers, and holds affordances.
     */
    @SuppressWarnings("unchecked")
    static boolean learned(Map<String, Object> report, String spaceID) {
        long extractionModules = 0;
        long characterisationModules = 0;
        for (Object o : (List<Object>) report.get("modules")) {
            Object type = ((Map<String, Object>) o).get("type");
            if (RelevantSensorChannelExtractionModule.class.getName().equals(type)) {
                extractionModules++;
            } else if (EventCharacterisationModule.class.getName().equals(type)) {
                characterisationModules++;
            }
        }
        Map<String, Object> space = null;
        for (Object o : (List<Object>) report.get("applicationSpaces")) {
            Map<String, Object> s = (Map<String, Object>) o;
            if (spaceID.equals(s.get("space")) && !((List<Object>) s.get("partitioners")).isEmpty()) {
                space = s;
            }
        }
        if (space == null) {
            return false;
        }
        Instant partitioned = Instant.MIN;
        Map<String, Long> setsOf = new java.util.HashMap<>();
        for (Object o : (List<Object>) space.get("partitioners")) {
            Map<String, Object> p = (Map<String, Object>) o;
            partitioned = later(partitioned, p.get("learned"));
            setsOf.put((String) p.get("name"), (Long) p.get("sets"));
        }
        if (fresh((List<Object>) space.get("channelExtractors"), partitioned).size() < extractionModules) {
            return false;
        }
        List<String> characterisers = fresh((List<Object>) space.get("eventCharacterisers"), partitioned);
        if (characterisers.size() < characterisationModules) {
            return false;
        }
        for (Object o : (List<Object>) report.get("repositories")) {
            for (Object b : (List<Object>) ((Map<String, Object>) o).get("behaviours")) {
                Map<String, Object> bm = (Map<String, Object>) b;
                if (!spaceID.equals(bm.get("behaviour")) || (Long) bm.get("affordances") == 0) {
                    continue;
                }
                Long sets = setsOf.get((String) bm.get("partitioner"));
                List<Object> used = (List<Object>) bm.getOrDefault("characterisers", List.of());
                if ((sets == null || sets.equals(bm.get("trajectorySets"))) && used.containsAll(characterisers)) {
                    return true;
                }
            }
        }
        return false;
    }

    /** The later of {@code t} and the ISO time {@code iso} (null: not known, {@code t}). */
    private static Instant later(Instant t, Object iso) {
        if (iso == null) {
            return t;
        }
        Instant i = Instant.parse((String) iso);
        return i.isAfter(t) ? i : t;
    }

    /** The names of the derived objects stored at or after {@code since} (or when their time is unknown). */
    @SuppressWarnings("unchecked")
    private static List<String> fresh(List<Object> objects, Instant since) {
        List<String> out = new ArrayList<>();
        for (Object o : objects) {
            Map<String, Object> m = (Map<String, Object>) o;
            Object t = m.get("learned");
            if (t == null || !Instant.parse((String) t).isBefore(since)) {
                out.add((String) m.get("name"));
            }
        }
        return out;
    }

    /** Whether something accepts connections at {@code host:port} (within a second). */
    private static boolean listens(String host, int port) {
        try (java.net.Socket s = new java.net.Socket()) {
            s.connect(new java.net.InetSocketAddress(host, port), 1000);
            return true;
        } catch (java.io.IOException e) {
            return false;
        }
    }

    /** "1 DSG", "2 DSGs". */
    static String plural(long n, String word) {
        return n + " " + word + (n == 1 ? "" : "s");
    }

    private static String when(Map<String, Object> x) {
        Object t = x.get("learned");
        return t == null ? "" : ", learned " + TIME.format(Instant.parse((String) t)) + " (revision " + x.get("revision") + ")";
    }

    private static String str(Object o) {
        return o == null ? "-" : o.toString();
    }

    private static void table(List<String[]> rows, StringBuilder b) {
        int[] w = new int[rows.get(0).length];
        for (String[] r : rows) {
            for (int i = 0; i < r.length; i++) {
                w[i] = Math.max(w[i], r[i].length());
            }
        }
        for (String[] r : rows) {
            StringBuilder line = new StringBuilder();
            for (int i = 0; i < r.length; i++) {
                line.append(r[i]);
                if (i < r.length - 1) {
                    line.append(" ".repeat(w[i] - r[i].length() + 2));
                }
            }
            b.append(line.toString().stripTrailing()).append('\n');
        }
    }

}
