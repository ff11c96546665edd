package macs.ofai.learning.modules.repository;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.rmi.NotBoundException;
import java.rmi.RemoteException;
import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import macs.ofai.learning.modules.management.DeploymentTls;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.management.TlsSettings;
import macs.ofai.learning.modules.management.TlsSetupException;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.tools.SerialFilter;

/**
 * Queries the Affordance Representation Repository from the command line, either reading its store
 * folder directly (read-only; safe while a repository module runs) or over RMI:
 *
 * <pre>
 * AffordanceQuery [--tls &lt;host folder&gt;] (--store &lt;dir&gt; | --url //host[:port]/ID) behaviours
 * AffordanceQuery [--tls &lt;host folder&gt;] (--store &lt;dir&gt; | --url //host[:port]/ID) list &lt;behaviour&gt;
 * AffordanceQuery [--tls &lt;host folder&gt;] (--store &lt;dir&gt; | --url //host[:port]/ID) predict [--behaviour &lt;b&gt;] &lt;cue event ID&gt;...
 * </pre>
 *
 * <p>{@code --tls} names this host's folder made by DeploymentCertificates (key store, trust store,
 * password file, deny list): the repository of a deployment across hosts is reached over TLS 1.3
 * with this host's certificate.
 *
 * <p>{@code list} prints one affordance a line: {@code cue event <TAB> behaviour <TAB> outcome event
 * <TAB> support <TAB> outcome channels <TAB> cue channels <TAB> characterisers} ("-" where there is
 * no cue). {@code predict} prints {@code behaviour <TAB> outcome event <TAB> matched cues <TAB>
 * support <TAB> outcome channels}. Exit status 0, 1 for a store or repository that cannot be
 * read, 2 for wrong usage.
 */
public final class AffordanceQuery {

    private static final String USAGE = "usage: AffordanceQuery [--tls <host folder>] (--store <dir> | --url //host[:port]/ID)"
            + " (behaviours | list <behaviour> | predict [--behaviour <b>] <cue event ID>...)";

    private AffordanceQuery() {
    }

    public static void main(String[] args) {
        SerialFilter.install();
        System.exit(run(args, System.out, System.err));
    }

    /** Runs the command; @return the exit status */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (args.length >= 2 && args[0].equals("--tls")) {
            try {
                DeploymentTls.install(DeploymentTls.load(TlsSettings.fromFolder(Path.of(args[1]))));
            } catch (TlsSetupException | IllegalStateException e) {
                err.println("--tls " + args[1] + ": " + e.getMessage());
                return 1;
            }
            args = Arrays.copyOfRange(args, 2, args.length);
        }
        if (args.length < 3 || !(args[0].equals("--store") || args[0].equals("--url"))) {
            err.println(USAGE);
            return 2;
        }
        Source source;
        try {
            source = args[0].equals("--store") ? new StoreSource(Path.of(args[1]))
                    : new RemoteSource(RmiEndpoints.ModuleURL.parse(args[1]));
        } catch (IOException | NotBoundException | IllegalArgumentException e) {
            err.println(args[1] + ": " + e.getMessage());
            return 1;
        }
        List<String> rest = Arrays.asList(args).subList(2, args.length);
        try {
            switch (rest.get(0)) {
                case "behaviours" -> source.behaviours().forEach(out::println);
                case "list" -> {
                    if (rest.size() != 2) {
                        err.println(USAGE);
                        return 2;
                    }
                    for (Affordance a : source.affordances(rest.get(1))) {
                        out.println((a.cue() == null ? "-" : a.cue().id()) + "\t" + a.behaviour() + "\t" + a.outcome().id()
                                + "\t" + a.support() + "\t" + String.join(",", a.outcome().channels()) + "\t"
                                + (a.cue() == null ? "-" : String.join(",", a.cue().channels())) + "\t"
                                + String.join(",", a.outcome().characterisers()));
                    }
                }
                case "predict" -> {
                    String behaviour = null;
                    int i = 1;
                    if (rest.size() > 2 && rest.get(1).equals("--behaviour")) {
                        behaviour = rest.get(2);
                        i = 3;
                    }
                    Set<String> cues = new LinkedHashSet<>(rest.subList(i, rest.size()));
                    if (cues.isEmpty()) {
                        err.println(USAGE);
                        return 2;
                    }
                    for (OutcomePrediction p : source.predict(behaviour, cues)) {
                        out.println(p.behaviour() + "\t" + p.outcome().id() + "\t" + String.join(",", p.matchedCues())
                                + "\t" + p.support() + "\t" + String.join(",", p.outcome().channels()));
                    }
                }
                default -> {
                    err.println(USAGE);
                    return 2;
                }
            }
        } catch (RemoteException e) {
            err.println(args[1] + ": " + e.getMessage());
            return 1;
        }
        return 0;
    }

    private interface Source {
        Set<String> behaviours() throws RemoteException;

        List<Affordance> affordances(String behaviour) throws RemoteException;

        List<OutcomePrediction> predict(String behaviour, Set<String> cues) throws RemoteException;
    }

    private static final class StoreSource implements Source {
        private final Map<String, BehaviourAffordances> entries;

        StoreSource(Path dir) throws IOException {
            this.entries = AffordanceStore.openReadOnly(dir).all();
        }

        @Override
        public Set<String> behaviours() {
            return entries.keySet();
        }

        @Override
        public List<Affordance> affordances(String behaviour) {
            return AffordanceQueries.affordances(entries, behaviour);
        }

        @Override
        public List<OutcomePrediction> predict(String behaviour, Set<String> cues) {
            return AffordanceQueries.predict(entries, behaviour, cues);
        }
    }

    private static final class RemoteSource implements Source {
        private final AffordanceRepresentationRepositoryInterface repo;

        RemoteSource(RmiEndpoints.ModuleURL url) throws RemoteException, NotBoundException {
            this.repo = url.lookup(AffordanceRepresentationRepositoryInterface.class);
        }

        @Override
        public Set<String> behaviours() throws RemoteException {
            return repo.getBehaviours();
        }

        @Override
        public List<Affordance> affordances(String behaviour) throws RemoteException {
            return repo.getAffordances(behaviour);
        }

        @Override
        public List<OutcomePrediction> predict(String behaviour, Set<String> cues) throws RemoteException {
            return repo.predictOutcomes(behaviour, cues);
        }
    }
}
