package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.rmi.NotBoundException;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.modules.management.DeploymentTls;
import macs.ofai.learning.modules.management.ModuleConfigException;
import macs.ofai.learning.modules.management.ModuleConfigReader;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.management.TlsSettings;
import macs.ofai.learning.modules.management.TlsSetupException;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.tools.SerialFilter;

/**
 * Asks the Affordance Representation Repository the planner's questions from the command line:
 * from its database directly (SQLite or PostgreSQL, read-only; safe while the module runs) or
 * from the running module over RMI. {@link #HELP} is the usage. Every answer is tab-separated
 * with a header line of column names; "-" stands for none.
 */
public final class AffordanceQuery {

    /** Exit status: answered. */
    public static final int OK = 0;
    /** Exit status: the repository cannot be reached or read. */
    public static final int UNREADABLE = 1;
    /** Exit status: wrong usage. */
    public static final int USAGE = 2;
    /** Exit status: the behaviour or event named is not in the repository. */
    public static final int NOT_FOUND = 3;
    /** Exit status: a cue TrajectorySet cannot be read or lacks a cue channel. */
    public static final int BAD_CUES = 4;

    static final String HELP = """
            AffordanceQuery: the questions a planner asks the Affordance Representation Repository

            usage: AffordanceQuery <source> <question>
                   AffordanceQuery --tls <host folder> <source> <question>
                   AffordanceQuery --help

            --tls <host folder>          this host's TLS folder (DeploymentCertificates: key store,
                                         trust store, password file, deny list), for a repository
                                         module of a deployment across hosts (--url over TLS 1.3)

            source:
              --store <folder|file>      the embedded SQLite database (the module's RepositoryLocation
                                         folder, or the .sqlite file), read-only
              --jdbc <url> [--user <u>] [--password-file <f>]
                                         a PostgreSQL database (user and password also from the
                                         environment: MACS_REPOSITORY_USER, MACS_REPOSITORY_PASSWORD)
              --config <LAModule file>   the database the repository module's config file names
              --url //host[:port]/ID     the running repository module, over RMI

            question:
              behaviours                               the behaviours with a current learning
              list <behaviour>                         its affordances, with their track records
              predict [--behaviour <b>] <cue event>... the outcomes these cue events predict
              predict <behaviour> --cues <TrajectorySet folder>...
                                         for each new TrajectorySet (a folder of <trajectory ID>/
                                         trajectory.xml, as an ApplicationSpacesModule stores it):
                                         the outcome foreseen from its pre-application view
                                         ("unknown" where the view is far from every cue
                                         prototype), its probability, the support, the cue
                                         event, every outcome's probability, who answered
              history <behaviour>                      its learning runs, oldest first
              doubtful                                 the DSGs whose predictions failed too often

            exit status: 0 answered, 1 the repository cannot be read, 2 wrong usage,
                         3 the behaviour or event named is not in the repository,
                         4 a cue TrajectorySet cannot be read or lacks a cue channel
            """;

    private AffordanceQuery() {
    }

    public static void main(String[] args) {
        SerialFilter.install();
        System.exit(run(args, System.out, System.err, System.getenv()));
    }

    /** Runs the command with the environment {@code env}; @return the exit status */
    public static int run(String[] args, PrintStream out, PrintStream err, Map<String, String> env) {
        if (args.length == 1 && (args[0].equals("--help") || args[0].equals("-h"))) {
            out.print(HELP);
            return OK;
        }
        List<String> rest = new ArrayList<>(List.of(args));
        if (rest.size() >= 2 && rest.get(0).equals("--tls")) {
            try {
                DeploymentTls.install(DeploymentTls.load(TlsSettings.fromFolder(Path.of(rest.get(1)))));
            } catch (TlsSetupException | IllegalStateException e) {
                err.println("AffordanceQuery: --tls " + rest.get(1) + ": " + e.getMessage());
                return UNREADABLE;
            }
            rest.subList(0, 2).clear();
        }
        Source source;
        try {
            source = source(rest, env);
        } catch (UsageException e) {
            err.println("AffordanceQuery: " + e.getMessage());
            err.print(HELP);
            return USAGE;
        } catch (IOException | NotBoundException | IllegalArgumentException e) {
            err.println("AffordanceQuery: " + e.getMessage());
            return UNREADABLE;
        }
        try (source) {
            return answer(source, rest, out, err);
        } catch (UsageException e) {
            err.println("AffordanceQuery: " + e.getMessage());
            err.print(HELP);
            return USAGE;
        } catch (IOException e) {
            err.println("AffordanceQuery: " + e.getMessage());
            return UNREADABLE;
        }
    }

    private static final class UsageException extends Exception {
        UsageException(String message) {
            super(message);
        }
    }

    /** Takes the source options off the front of {@code rest}. */
    private static Source source(List<String> rest, Map<String, String> env)
            throws UsageException, IOException, NotBoundException {
        if (rest.size() < 2) {
            throw new UsageException(rest.isEmpty() ? "no source and no question" : "no question");
        }
        String kind = rest.remove(0);
        String where = rest.remove(0);
        switch (kind) {
            case "--store" -> {
                return Source.of(AffordanceDatabase.openForReading(DatabaseLocation.sqlite(Path.of(where))));
            }
            case "--jdbc" -> {
                String user = env.get(DatabaseLocation.USER_VARIABLE);
                Path passwordFile = null;
                while (rest.size() >= 2 && (rest.get(0).equals("--user") || rest.get(0).equals("--password-file"))) {
                    String opt = rest.remove(0);
                    String value = rest.remove(0);
                    if (opt.equals("--user")) {
                        user = value;
                    } else {
                        passwordFile = Path.of(value);
                    }
                }
                DatabaseLocation loc = DatabaseLocation.jdbc(where, user, DatabaseLocation.password(passwordFile, env));
                return Source.of(AffordanceDatabase.openForReading(loc));
            }
            case "--config" -> {
                AffordanceRepresentationRepository.Settings s;
                try {
                    s = AffordanceRepresentationRepository.Settings.of(ModuleConfigReader.read(Path.of(where)).parameters(), env);
                } catch (ModuleConfigException e) {
                    throw new IOException(e.getMessage(), e);
                }
                return Source.of(AffordanceDatabase.openForReading(s.database()));
            }
            case "--url" -> {
                return new Source(RmiEndpoints.ModuleURL.parse(where)
                        .lookup(AffordanceRepresentationRepositoryInterface.class), null);
            }
            default -> throw new UsageException("unknown source '" + kind + "'");
        }
    }

    private static int answer(Source s, List<String> rest, PrintStream out, PrintStream err)
            throws UsageException, IOException {
        AffordanceRepresentationRepositoryInterface source = s.repo();
        if (rest.isEmpty()) {
            throw new UsageException("no question");
        }
        String question = rest.get(0);
        List<String> args = rest.subList(1, rest.size());
        switch (question) {
            case "behaviours" -> {
                none(args, question);
                out.println("behaviour");
                source.getBehaviours().forEach(out::println);
                return OK;
            }
            case "list" -> {
                String b = one(args, question);
                if (!known(source, b, err)) {
                    return NOT_FOUND;
                }
                Map<String, TrackRecord> records = new java.util.HashMap<>();
                for (TrackRecord t : source.getTrackRecords(b)) {
                    records.put(t.cueEventID() + "\0" + t.outcomeEventID(), t);
                }
                BehaviourAffordances entry = source.getBehaviourAffordances(b);
                out.println("cue_event\tbehaviour\toutcome_event\tsupport\toutcome_channels\tcue_channels\tcharacterisers"
                        + "\tuses\tfailures\tdoubtful\tcue\toutcome");
                for (Affordance a : source.getAffordances(b)) {
                    String cue = a.cue() == null ? null : a.cue().id();
                    TrackRecord t = records.get(cue + "\0" + a.outcome().id());
                    out.println(dash(cue) + "\t" + a.behaviour() + "\t" + a.outcome().id() + "\t" + a.support() + "\t"
                            + list(a.outcome().channels()) + "\t" + (a.cue() == null ? "-" : list(a.cue().channels()))
                            + "\t" + list(a.outcome().characterisers()) + "\t" + (t == null ? 0 : t.uses()) + "\t"
                            + (t == null ? 0 : t.failures()) + "\t" + (t != null && t.doubtful()) + "\t"
                            + (a.cue() == null || entry == null ? "-" : words(entry, a.cue())) + "\t"
                            + (entry == null ? "-" : words(entry, a.outcome())));
                }
                return OK;
            }
            case "predict" -> {
                if (args.size() >= 2 && args.get(1).equals("--cues")) {
                    return predictFromCues(source, args.get(0), args.subList(2, args.size()), out, err);
                }
                String behaviour = null;
                List<String> cueArgs = args;
                if (args.size() >= 2 && args.get(0).equals("--behaviour")) {
                    behaviour = args.get(1);
                    cueArgs = args.subList(2, args.size());
                }
                if (cueArgs.isEmpty()) {
                    throw new UsageException("predict: name at least one cue event");
                }
                if (behaviour != null && !known(source, behaviour, err)) {
                    return NOT_FOUND;
                }
                Set<String> cues = new LinkedHashSet<>(cueArgs);
                Set<String> unknown = new TreeSet<>();
                for (String c : cues) {
                    AffordanceEvent e = source.getEvent(c);
                    if (e == null || e.kind() != AffordanceEvent.Kind.CUE) {
                        unknown.add(c);
                    }
                }
                if (!unknown.isEmpty()) {
                    err.println("AffordanceQuery: no cue event " + String.join(", ", unknown) + " in the repository");
                    if (unknown.size() == cues.size()) {
                        return NOT_FOUND;
                    }
                }
                out.println("behaviour\toutcome_event\tmatched_cues\tsupport\toutcome_channels");
                for (OutcomePrediction p : source.predictOutcomes(behaviour, cues)) {
                    out.println(p.behaviour() + "\t" + p.outcome().id() + "\t" + String.join(",", p.matchedCues())
                            + "\t" + p.support() + "\t" + list(p.outcome().channels()));
                }
                return OK;
            }
            case "history" -> {
                String b = one(args, question);
                List<LearningRun> runs = source.getHistory(b);
                if (runs.isEmpty()) {
                    err.println("AffordanceQuery: behaviour '" + b + "' was never stored in the repository");
                    return NOT_FOUND;
                }
                out.println("run\tlearned_at\tstored_at\ttrajectory_sets\taffordances\tcurrent\treplaced_by\tdoubtful_dsgs\tsource");
                for (LearningRun r : runs) {
                    out.println(r.runID() + "\t" + java.time.Instant.ofEpochMilli(r.learnedAtMillis()) + "\t"
                            + java.time.Instant.ofEpochMilli(r.storedAtMillis()) + "\t" + r.trajectorySets() + "\t"
                            + r.affordances() + "\t" + r.current() + "\t" + (r.replacedBy() == 0 ? "-" : r.replacedBy())
                            + "\t" + (r.doubtfulDsgs().isEmpty() ? "-" : r.doubtfulDsgs().stream().map(String::valueOf)
                                    .collect(java.util.stream.Collectors.joining(","))) + "\t" + r.source());
                }
                return OK;
            }
            case "doubtful" -> {
                none(args, question);
                out.println("behaviour\tpartitioner\trun\tdsg\tuses\tfailures\tmarked_at");
                for (DoubtfulDsg d : source.getDoubtfulDsgs()) {
                    out.println(d.behaviour() + "\t" + d.partitioner() + "\t" + d.runID() + "\t" + d.dsg() + "\t" + d.uses()
                            + "\t" + d.failures() + "\t" + java.time.Instant.ofEpochMilli(d.markedAtMillis()));
                }
                return OK;
            }
            default -> throw new UsageException("unknown question '" + question + "'");
        }
    }

    /**
     * {@code predict <behaviour> --cues <folder>...}: a line per folder, in the order given; the
     * first folder that cannot be read or compared ends the answer (exit {@link #BAD_CUES}).
     */
    private static int predictFromCues(AffordanceRepresentationRepositoryInterface source, String behaviour,
            List<String> folders, PrintStream out, PrintStream err) throws UsageException, IOException {
        if (folders.isEmpty()) {
            throw new UsageException("predict " + behaviour + " --cues: name at least one TrajectorySet folder");
        }
        if (!known(source, behaviour, err)) {
            return NOT_FOUND;
        }
        // Read and compare every set before printing: an answer appears whole or not at all.
        List<String> lines = new ArrayList<>();
        for (String f : folders) {
            CuePrediction p;
            try {
                p = source.predict(behaviour, CueMatch.readSet(Path.of(f)));
            } catch (CueMatch.CueException e) {
                err.println("AffordanceQuery: " + e.getMessage());
                return BAD_CUES;
            } catch (IllegalArgumentException e) {
                err.println("AffordanceQuery: TrajectorySet folder " + f + ": " + e.getMessage());
                return BAD_CUES;
            }
            StringBuilder dist = new StringBuilder();
            for (CuePrediction.Outcome o : p.outcomes()) {
                dist.append(dist.isEmpty() ? "" : ",").append(o.event()).append('=').append(fixed(o.probability()));
            }
            lines.add(f + "\t" + (p.unknown() ? "unknown" : p.outcome().event()) + "\t" + fixed(p.confidence()) + "\t"
                    + p.support() + "\t" + dash(p.cueEvent()) + "\t" + fixed(p.cueDistance()) + "\t" + dist + "\t"
                    + p.method());
        }
        out.println("cues\toutcome_event\tconfidence\tsupport\tcue_event\tcue_distance\toutcomes\tmethod");
        lines.forEach(out::println);
        return OK;
    }

    private static String words(BehaviourAffordances entry, AffordanceEvent e) {
        String w = AffordanceWords.describe(entry, e).replace('\t', ' ');
        return w.isEmpty() ? "-" : w;
    }

    private static String fixed(double v) {
        return Double.isNaN(v) ? "-" : String.format(java.util.Locale.ROOT, "%.3f", v);
    }

    private static boolean known(AffordanceRepresentationRepositoryInterface source, String behaviour, PrintStream err)
            throws IOException {
        Set<String> all = source.getBehaviours();
        if (all.contains(behaviour)) {
            return true;
        }
        err.println("AffordanceQuery: no behaviour '" + behaviour + "' in the repository (it holds: "
                + (all.isEmpty() ? "none" : String.join(", ", all)) + ")");
        return false;
    }

    private static void none(List<String> args, String question) throws UsageException {
        if (!args.isEmpty()) {
            throw new UsageException(question + " takes no argument");
        }
    }

    private static String one(List<String> args, String question) throws UsageException {
        if (args.size() != 1) {
            throw new UsageException(question + " takes one behaviour");
        }
        return args.get(0);
    }

    private static String dash(String s) {
        return s == null ? "-" : s;
    }

    private static String list(java.util.Collection<String> c) {
        return c.isEmpty() ? "-" : String.join(",", c);
    }

    /**
     * Where the answers come from: the running module, or the module's interface over a database
     * opened here for reading (closed at the end).
     */
    private record Source(AffordanceRepresentationRepositoryInterface repo, AffordanceRepresentationRepository local)
            implements AutoCloseable {

        static Source of(AffordanceDatabase db) {
            AffordanceRepresentationRepository r = new AffordanceRepresentationRepository("AffordanceQuery", db);
            return new Source(r, r);
        }

        @Override
        public void close() {
            if (local != null) {
                local.close();
            }
        }
    }
}
