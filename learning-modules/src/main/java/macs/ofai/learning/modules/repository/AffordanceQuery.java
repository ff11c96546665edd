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

import macs.ofai.learning.command.CommandLine;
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

    private static final CommandLine.Option TLS = CommandLine.Option.value("--tls", "<host folder>",
            "this host's TLS folder (DeploymentCertificates), for a repository module across hosts (--url over TLS 1.3)");
    private static final CommandLine.Option STORE = CommandLine.Option.value("--store", "<folder|file>",
            "source: the embedded SQLite database (the module's RepositoryLocation folder, or the .sqlite file), read-only");
    private static final CommandLine.Option JDBC = CommandLine.Option.value("--jdbc", "<url>",
            "source: a PostgreSQL database (user and password also from MACS_REPOSITORY_USER, MACS_REPOSITORY_PASSWORD)");
    private static final CommandLine.Option USER = CommandLine.Option.value("--user", "<u>", "with --jdbc: the user");
    private static final CommandLine.Option PASSWORD_FILE = CommandLine.Option.value("--password-file", "<f>",
            "with --jdbc: a file holding the password");
    private static final CommandLine.Option CONFIG = CommandLine.Option.value("--config", "<LAModule file>",
            "source: the database the repository module's config file names");
    private static final CommandLine.Option URL = CommandLine.Option.value("--url", "//host[:port]/ID",
            "source: the running repository module, over RMI");
    private static final CommandLine.Option BEHAVIOUR = CommandLine.Option.value("--behaviour", "<b>",
            "predict: only the affordances of this behaviour");
    private static final CommandLine.Option CUES = CommandLine.Option.flag("--cues",
            "predict: the arguments are new TrajectorySet folders (<trajectory ID>/trajectory.xml each), foreseen from"
                    + " their pre-application views");
    private static final List<CommandLine.Option> SOURCES = List.of(STORE, JDBC, CONFIG, URL);
    private static final List<CommandLine.Option> OPTIONS = List.of(TLS, STORE, JDBC, USER, PASSWORD_FILE, CONFIG, URL,
            BEHAVIOUR, CUES);

    /** The questions, declared once: the parsing of their arguments and the usage come from here. */
    static final List<CommandLine> QUESTIONS = List.of(
            CommandLine.of("behaviours", List.of(), List.of()),
            CommandLine.of("list", List.of(), List.of("<behaviour>")),
            CommandLine.of("predict", List.of(BEHAVIOUR), List.of("<cue event>...")),
            CommandLine.of("predict", List.of(CUES.asRequired()), List.of("<behaviour>", "<TrajectorySet folder>...")),
            CommandLine.of("history", List.of(), List.of("<behaviour>")),
            CommandLine.of("doubtful", List.of(), List.of()));
    private static final String[] ANSWERS = {
        "the behaviours with a current learning",
        "its affordances, with their track records",
        "the outcomes these cue events predict",
        "for each new TrajectorySet: the outcome foreseen from its pre-application view (\"unknown\" where it is\n"
                + "           far from every cue prototype), its probability, the support, the cue event, every\n"
                + "           outcome's probability, who answered",
        "its learning runs, oldest first",
        "the DSGs whose predictions failed too often"};
    /** The whole command line: the source options anywhere, then the question and its arguments. */
    private static final CommandLine COMMAND = CommandLine.of("AffordanceQuery", OPTIONS, List.of("<question>",
            "[<argument>...]"));

    static final String HELP = help();

    private static String help() {
        StringBuilder b = new StringBuilder("AffordanceQuery: the questions a planner asks the Affordance Representation"
                + " Repository\n\n");
        for (int i = 0; i < QUESTIONS.size(); i++) {
            b.append(QUESTIONS.get(i).usage(i == 0 ? "usage: AffordanceQuery [--tls <host folder>] <source> "
                    : "       AffordanceQuery [--tls <host folder>] <source> ", "           ")).append('\n');
            b.append("           ").append(ANSWERS[i]).append('\n');
        }
        return b.append("<source>: --store, --jdbc [--user] [--password-file], --config or --url\n\n")
                .append(CommandLine.help(List.of(new CommandLine("", OPTIONS, List.of())))).append("\n\n").append("""
                exit status: 0 answered, 1 the repository cannot be read, 2 wrong usage,
                             3 the behaviour or event named is not in the repository,
                             4 a cue TrajectorySet cannot be read or lacks a cue channel
                """).toString();
    }

    private AffordanceQuery() {
    }

    public static void main(String[] args) {
        SerialFilter.install();
        System.exit(run(args, System.out, System.err, System.getenv()));
    }

    /** Runs the command with the environment {@code env}; @return the exit status */
    public static int run(String[] args, PrintStream out, PrintStream err, Map<String, String> env) {
        CommandLine.Parsed given;
        try {
            given = COMMAND.parse(List.of(args));
            if (!given.help()) {
                check(given);
            }
        } catch (CommandLine.UsageException | UsageException e) {
            err.println("AffordanceQuery: " + e.getMessage().replaceFirst("^AffordanceQuery: ", ""));
            err.print(HELP);
            return USAGE;
        }
        if (given.help()) {
            out.print(HELP);
            return OK;
        }
        if (given.has(TLS.name())) {
            String folder = given.value(TLS.name()).orElseThrow();
            try {
                DeploymentTls.install(DeploymentTls.load(TlsSettings.fromFolder(Path.of(folder))));
            } catch (TlsSetupException | IllegalStateException e) {
                err.println("AffordanceQuery: --tls " + folder + ": " + e.getMessage());
                return UNREADABLE;
            }
        }
        Source source;
        try {
            source = source(given, env);
        } catch (IOException | NotBoundException | IllegalArgumentException e) {
            err.println("AffordanceQuery: " + e.getMessage());
            return UNREADABLE;
        }
        try (source) {
            return answer(source, given, out, err);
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

    /**
     * Checks what the declarations cannot: one source, its options only with it, the question's
     * options and arguments (by its declaration).
     */
    private static void check(CommandLine.Parsed given) throws UsageException, CommandLine.UsageException {
        List<String> sources = SOURCES.stream().map(CommandLine.Option::name).filter(given::has).toList();
        if (sources.size() != 1) {
            throw new UsageException(sources.isEmpty() ? "no source (--store, --jdbc, --config or --url)"
                    : "one source only, not " + String.join(" and ", sources));
        }
        for (CommandLine.Option o : List.of(USER, PASSWORD_FILE)) {
            if (given.has(o.name()) && !given.has(JDBC.name())) {
                throw new UsageException(o.name() + " goes with --jdbc");
            }
        }
        String question = given.argument("<question>").orElseThrow();
        List<String> words = given.arguments("<argument>");
        CommandLine declared = question(given);
        if (declared == null) {
            throw new UsageException(QUESTIONS.stream().anyMatch(q -> q.name().equals(question))
                    ? "predict takes either --behaviour or --cues, not both"
                    : "unknown question '" + question + "' (questions: behaviours, list, predict, history, doubtful)");
        }
        for (CommandLine.Option o : List.of(BEHAVIOUR, CUES)) {
            if (given.has(o.name()) && declared.options().stream().noneMatch(d -> d.name().equals(o.name()))) {
                throw new UsageException(o.name() + " is an option of " + (o == CUES ? "predict <behaviour> --cues"
                        : "predict <cue event>...") + ", not of " + question);
            }
        }
        // its options were taken with the others: its arguments by its declaration
        new CommandLine(declared.name(), List.of(), declared.arguments()).parse(words);
    }

    /** The declaration of the question given (predict: by --cues), or null. */
    private static CommandLine question(CommandLine.Parsed given) {
        String q = given.argument("<question>").orElse("");
        if (q.equals("predict")) {
            if (given.has(CUES.name()) && given.has(BEHAVIOUR.name())) {
                return null;
            }
            return given.has(CUES.name()) ? QUESTIONS.get(3) : QUESTIONS.get(2);
        }
        return QUESTIONS.stream().filter(c -> c.name().equals(q)).findFirst().orElse(null);
    }

    /** Opens the one source given. */
    private static Source source(CommandLine.Parsed given, Map<String, String> env) throws IOException, NotBoundException {
        if (given.has(STORE.name())) {
            return Source.of(AffordanceDatabase.openForReading(DatabaseLocation.sqlite(Path.of(given.value(STORE.name())
                    .orElseThrow()))));
        }
        if (given.has(JDBC.name())) {
            String user = given.value(USER.name()).orElse(env.get(DatabaseLocation.USER_VARIABLE));
            Path passwordFile = given.value(PASSWORD_FILE.name()).map(Path::of).orElse(null);
            DatabaseLocation loc = DatabaseLocation.jdbc(given.value(JDBC.name()).orElseThrow(), user,
                    DatabaseLocation.password(passwordFile, env));
            return Source.of(AffordanceDatabase.openForReading(loc));
        }
        if (given.has(CONFIG.name())) {
            AffordanceRepresentationRepository.Settings s;
            try {
                s = AffordanceRepresentationRepository.Settings.of(ModuleConfigReader.read(Path.of(given.value(
                        CONFIG.name()).orElseThrow())).parameters(), env);
            } catch (ModuleConfigException e) {
                throw new IOException(e.getMessage(), e);
            }
            return Source.of(AffordanceDatabase.openForReading(s.database()));
        }
        return new Source(RmiEndpoints.ModuleURL.parse(given.value(URL.name()).orElseThrow())
                .lookup(AffordanceRepresentationRepositoryInterface.class), null);
    }

    private static int answer(Source s, CommandLine.Parsed given, PrintStream out, PrintStream err) throws IOException {
        AffordanceRepresentationRepositoryInterface source = s.repo();
        String question = given.argument("<question>").orElseThrow();
        List<String> args = given.arguments("<argument>");
        switch (question) {
            case "behaviours" -> {
                out.println("behaviour");
                source.getBehaviours().forEach(out::println);
                return OK;
            }
            case "list" -> {
                String b = args.get(0);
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
                if (given.has(CUES.name())) {
                    return predictFromCues(source, args.get(0), args.subList(1, args.size()), out, err);
                }
                String behaviour = given.value(BEHAVIOUR.name()).orElse(null);
                List<String> cueArgs = args;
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
                String b = args.get(0);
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
                out.println("behaviour\tpartitioner\trun\tdsg\tuses\tfailures\tmarked_at");
                for (DoubtfulDsg d : source.getDoubtfulDsgs()) {
                    out.println(d.behaviour() + "\t" + d.partitioner() + "\t" + d.runID() + "\t" + d.dsg() + "\t" + d.uses()
                            + "\t" + d.failures() + "\t" + java.time.Instant.ofEpochMilli(d.markedAtMillis()));
                }
                return OK;
            }
            default -> throw new IllegalStateException("question '" + question + "' passed the check");
        }
    }

    /**
     * {@code predict <behaviour> --cues <folder>...}: a line per folder, in the order given; the
     * first folder that cannot be read or compared ends the answer (exit {@link #BAD_CUES}).
     */
    private static int predictFromCues(AffordanceRepresentationRepositoryInterface source, String behaviour,
            List<String> folders, PrintStream out, PrintStream err) throws IOException {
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
