package macs.ofai.learning.modules.it;

import java.io.IOException;
import java.io.InputStream;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.lang.reflect.Method;
import java.nio.file.Files;
import java.nio.file.Path;
import java.rmi.Remote;
import java.rmi.registry.LocateRegistry;
import java.rmi.registry.Registry;
import java.rmi.server.RMIClientSocketFactory;
import java.util.Arrays;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import javax.net.ssl.SSLContext;
import javax.rmi.ssl.SslRMIClientSocketFactory;

import evil.Payload;
import macs.ofai.learning.modules.management.DeploymentTls;
import macs.ofai.learning.modules.management.RmiEndpoints;
import macs.ofai.learning.modules.management.TlsRmiClientSocketFactory;
import macs.ofai.learning.modules.management.TlsSettings;
import macs.ofai.learning.modules.rmi.AffordanceRepresentationRepositoryInterface;
import macs.ofai.learning.modules.rmi.ApplicationSpacesModuleInterface;
import macs.ofai.tools.SerialFilter;

/**
 * An RMI client for the TLS tests, run as a JVM of its own (in a network namespace where the test
 * has several hosts), printing one line per operation: {@code <operation>: OK <result>} or
 * {@code <operation>: REFUSED <exception chain>}.
 *
 * <pre>
 * TlsProbe member &lt;host folder&gt; &lt;registry host:port&gt; &lt;command&gt; [args]
 *   list                                   the registry's names
 *   count &lt;module&gt; &lt;space&gt;                 getNumberOfTrajectorySets
 *   add &lt;module&gt; &lt;space&gt; &lt;set&gt;              addTrajectorySet of a small set
 *   hostile &lt;module&gt; &lt;space&gt; &lt;marker&gt;        addTrajectorySet carrying an evil.Payload
 *   stop &lt;module&gt;                          a raw call of the module's stopModule()
 *   save-stub &lt;module&gt; &lt;file&gt;              the module's stub, serialised into a file
 *   behaviours &lt;repository&gt;                the repository's behaviours
 *   await-count &lt;module&gt; &lt;space&gt; &lt;n&gt; &lt;s&gt;     waits up to s seconds until the space holds n sets
 *   await-behaviour &lt;repository&gt; &lt;b&gt; &lt;s&gt;    waits up to s seconds until the repository has affordances of b
 *   ids &lt;module&gt; &lt;space&gt;                   the space's TrajectorySet IDs
 * TlsProbe intruder (none|&lt;key host folder&gt;) &lt;trust host folder&gt; (tls|plain) &lt;registry host:port&gt; &lt;stub file&gt; &lt;space&gt;
 *   list, read, add and stop through the JDK's own SslRMIClientSocketFactory (tls) or plain RMI,
 *   with the stub's endpoint and object ID
 * </pre>
 * Exit status 0 when every operation ended as printed (refusals included).
 */
public final class TlsProbe {

    private TlsProbe() {
    }

    public static void main(String[] args) throws Exception {
        if (args[0].equals("member")) {
            SerialFilter.install(); // an outsider has no filter: it swaps the stubs' socket factories
            DeploymentTls.install(DeploymentTls.load(TlsSettings.fromFolder(Path.of(args[1]))));
            member(RmiEndpoints.RegistryAddress.parse(args[2]), Arrays.asList(args).subList(3, args.length));
        } else {
            intruder(args);
        }
        System.out.flush();
        System.exit(0);
    }

    private static void member(RmiEndpoints.RegistryAddress registry, List<String> cmd) throws Exception {
        String op = cmd.get(0);
        try {
            switch (op) {
                case "list" -> report(op, Arrays.toString(sorted(RmiEndpoints.registryAt(registry).list())));
                case "count" -> report(op, Integer.toString(asm(registry, cmd.get(1)).getNumberOfTrajectorySets(cmd.get(2))));
                case "add" -> {
                    asm(registry, cmd.get(1)).addTrajectorySet(cmd.get(2), TestSets.of(cmd.get(3), 2, 20));
                    report(op, cmd.get(3));
                }
                case "hostile" -> {
                    ApplicationSpacesModuleInterface m = asm(registry, cmd.get(1));
                    Method add = ApplicationSpacesModuleInterface.class.getMethod("addTrajectorySet", String.class,
                            macs.ofai.learning.data.TrajectorySet.class);
                    SerialFilterIT.rawCall(m, add, cmd.get(2), new Payload(Path.of(cmd.get(3))));
                    report(op, "accepted");
                }
                case "stop" -> report(op, String.valueOf(stop(new RmiEndpoints.ModuleURL(registry, cmd.get(1)).lookup())));
                case "save-stub" -> {
                    Remote stub = new RmiEndpoints.ModuleURL(registry, cmd.get(1)).lookup();
                    try (ObjectOutputStream out = new ObjectOutputStream(Files.newOutputStream(Path.of(cmd.get(2))))) {
                        out.writeObject(stub);
                    }
                    report(op, stub.toString());
                }
                case "behaviours" -> report(op, new TreeSet<>(new RmiEndpoints.ModuleURL(registry, cmd.get(1))
                        .lookup(AffordanceRepresentationRepositoryInterface.class).getBehaviours()).toString());
                case "await-count" -> {
                    int n = Integer.parseInt(cmd.get(3));
                    long end = System.nanoTime() + Long.parseLong(cmd.get(4)) * 1_000_000_000L;
                    int have = -1;
                    while (System.nanoTime() < end) {
                        try {
                            have = asm(registry, cmd.get(1)).getNumberOfTrajectorySets(cmd.get(2));
                        } catch (java.rmi.RemoteException | java.rmi.NotBoundException e) {
                            have = -1; // not up yet
                        }
                        if (have >= n) {
                            break;
                        }
                        Thread.sleep(500);
                    }
                    report(op, Integer.toString(have));
                }
                case "await-behaviour" -> {
                    long end = System.nanoTime() + Long.parseLong(cmd.get(3)) * 1_000_000_000L;
                    int found = 0;
                    while (System.nanoTime() < end) {
                        try {
                            found = new RmiEndpoints.ModuleURL(registry, cmd.get(1))
                                    .lookup(AffordanceRepresentationRepositoryInterface.class).getAffordances(cmd.get(2)).size();
                        } catch (java.rmi.RemoteException | java.rmi.NotBoundException e) {
                            found = 0;
                        }
                        if (found > 0) {
                            break;
                        }
                        Thread.sleep(1000);
                    }
                    report(op, Integer.toString(found));
                }
                case "ids" -> report(op, new TreeSet<>(asm(registry, cmd.get(1)).getTrajectorySetIDs(cmd.get(2))).toString());
                default -> throw new IllegalArgumentException("unknown command " + cmd);
            }
        } catch (Exception e) {
            refused(op, e);
        }
    }

    private static void intruder(String[] args) throws Exception {
        Path key = args[1].equals("none") ? null : Path.of(args[1]);
        Path trust = Path.of(args[2]);
        boolean tls = args[3].equals("tls");
        RmiEndpoints.RegistryAddress registry = RmiEndpoints.RegistryAddress.parse(args[4]);
        Path stubFile = Path.of(args[5]);
        String space = args[6];
        RMIClientSocketFactory csf = null;
        if (tls) {
            SSLContext.setDefault(HostileTls.context(key, trust));
            csf = new SslRMIClientSocketFactory();
        }
        try {
            Registry r = csf == null ? LocateRegistry.getRegistry(registry.host(), registry.port())
                    : LocateRegistry.getRegistry(registry.host(), registry.port(), csf);
            report("list", Arrays.toString(r.list()));
        } catch (Exception e) {
            refused("list", e);
        }
        Remote stub;
        try (InputStream in = Files.newInputStream(stubFile); ObjectInputStream ois = new Swapping(in, csf)) {
            stub = (Remote) ois.readObject();
        }
        ApplicationSpacesModuleInterface m = (ApplicationSpacesModuleInterface) stub;
        try {
            report("read", m.getApplicationSpaceIDs().toString());
        } catch (Exception e) {
            refused("read", e);
        }
        try {
            m.addTrajectorySet(space, TestSets.of("intruded", 2, 20));
            report("add", "intruded");
        } catch (Exception e) {
            refused("add", e);
        }
        try {
            report("stop", String.valueOf(stop(stub)));
        } catch (Exception e) {
            refused("stop", e);
        }
    }

    private static ApplicationSpacesModuleInterface asm(RmiEndpoints.RegistryAddress registry, String id) throws Exception {
        return new RmiEndpoints.ModuleURL(registry, id).lookup(ApplicationSpacesModuleInterface.class);
    }

    /** A raw RMI call of the module's stopModule() (no remote interface declares it). */
    private static Object stop(Remote stub) throws Exception {
        Method stop = StopModule.class.getMethod("stopModule");
        return SerialFilterIT.rawCall(stub, stop);
    }

    /** The signature the modules' stopModule() has, for its RMI method hash. */
    public interface StopModule {
        void stopModule();
    }

    /** Reads a serialised stub with its socket factory replaced by {@code replacement} (null: plain RMI). */
    private static final class Swapping extends ObjectInputStream {
        private final RMIClientSocketFactory replacement;

        Swapping(InputStream in, RMIClientSocketFactory replacement) throws IOException {
            super(in);
            this.replacement = replacement;
            enableResolveObject(true);
        }

        @Override
        protected Object resolveObject(Object obj) {
            return obj instanceof TlsRmiClientSocketFactory ? replacement : obj;
        }
    }

    private static String[] sorted(String[] names) {
        Set<String> s = new TreeSet<>(List.of(names));
        return s.toArray(String[]::new);
    }

    private static void report(String op, String result) {
        System.out.println(op + ": OK " + result);
    }

    private static void refused(String op, Throwable e) {
        StringBuilder b = new StringBuilder();
        for (Throwable c = e; c != null; c = c.getCause()) {
            b.append(b.length() == 0 ? "" : " <- ").append(c.getClass().getName()).append(": ").append(c.getMessage());
        }
        System.out.println(op + ": REFUSED " + b.toString().replace('\n', ' '));
    }
}
