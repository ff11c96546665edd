package macs.ofai.learning.modules.management;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;

/**
 * One deployment of the learning architecture (DESIGN 9): the LAModule files and other programs
 * it runs, the host each runs on, its registry and where the processes log. Read by
 * {@link DeploymentReader} from a file valid against {@code dtd/deployment.dtd}; started, watched,
 * queried and stopped by {@link Architecture}.
 *
 * @param file        the deployment file
 * @param name        its name (state file {@code var/run/<name>.json})
 * @param description one line saying what it is, or ""
 * @param logs        the folder of the processes' logs
 * @param registry    the registry the modules bind in
 * @param hosts       host name to address
 * @param processes   the processes in start order (dependencies first)
 */
public record Deployment(Path file, String name, String description, Path logs, RmiEndpoints.RegistryAddress registry,
        Map<String, String> hosts, List<Process> processes) {

    /** Restarts of a process that dies, unless the file says otherwise. */
    public static final int DEFAULT_RESTARTS = 5;
    /** Seconds a process may take to come up, unless the file says otherwise. */
    public static final int DEFAULT_WAIT_SECONDS = 60;

    public Deployment {
        Objects.requireNonNull(file, "file");
        hosts = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(hosts));
        processes = List.copyOf(processes);
    }

    /** One process of a deployment: an LAModule run by ModuleManager, or another program. */
    public sealed interface Process permits Module, Program {
        /** Returns its ID: the module's LAModule ID, or the program's. */
        String id();

        /** Returns the host it runs on, or null for this machine. */
        String host();

        /** Returns the IDs that must be up before it. */
        List<String> after();

        /** Returns how often it is restarted after it died. */
        int restarts();

        /** Returns the seconds it may take to come up. */
        int waitSeconds();

        /** Returns the line of its element in the deployment file. */
        int line();
    }

    /**
     * A module: its config file, read.
     *
     * @param config the LAModule file as read
     */
    public record Module(ModuleConfig config, String host, List<String> after, int restarts, int waitSeconds, int line)
            implements Process {
        public Module {
            after = List.copyOf(after);
        }

        @Override
        public String id() {
            return config.id();
        }
    }

    /**
     * Another program: a main class of the class path with its arguments.
     *
     * @param id    its ID (and log name)
     * @param main  the main class
     * @param args  its arguments
     * @param ready when it is up: {@code port:N}, {@code log:TEXT}, or null (alive after a second)
     */
    public record Program(String id, String main, List<String> args, String ready, String host, List<String> after,
            int restarts, int waitSeconds, int line) implements Process {
        public Program {
            args = List.copyOf(args);
            after = List.copyOf(after);
        }
    }

    /** Returns the modules, in start order. */
    public List<Module> modules() {
        List<Module> out = new ArrayList<>();
        for (Process p : processes) {
            if (p instanceof Module m) {
                out.add(m);
            }
        }
        return out;
    }

    /** Returns the process of ID {@code id}. */
    public Optional<Process> process(String id) {
        return processes.stream().filter(p -> p.id().equals(id)).findFirst();
    }

    /** Returns the first module of {@code type} (a class name), if any. */
    public Optional<Module> moduleOfType(String type) {
        return modules().stream().filter(m -> m.config().type().equals(type)).findFirst();
    }

    /** Returns the processes that run on {@code host} (null: those without a host). */
    public List<Process> on(String host) {
        return processes.stream().filter(p -> Objects.equals(p.host(), host)).toList();
    }

    /**
     * Returns the registry module {@code m} binds in: its RegistryHost, with the deployment
     * registry's port where it names none; for a module placed on a host whose RegistryHost is
     * loopback, that host's address ({@link Placement}).
     */
    public RmiEndpoints.RegistryAddress registryOf(Module m) {
        RmiEndpoints.RegistryAddress a = RmiEndpoints.RegistryAddress.parse(m.config().registryHost(), registry.port());
        String address = m.host() == null ? null : hosts.get(m.host());
        if (address != null && RmiEndpoints.isLoopback(a.host())) {
            // a module placed on a host binds in that host's registry (Placement derives its RegistryHost)
            return new RmiEndpoints.RegistryAddress(address, a.port());
        }
        return a;
    }

    /** Returns the URL of module {@code id} at its registry (the deployment's for an unknown ID). */
    public RmiEndpoints.ModuleURL urlOf(String id) {
        for (Module m : modules()) {
            if (m.id().equals(id)) {
                return new RmiEndpoints.ModuleURL(registryOf(m), id);
            }
        }
        return new RmiEndpoints.ModuleURL(registry, id);
    }

    /** Returns the registries the modules of {@code host} (null: this machine's) bind in, in order. */
    public List<RmiEndpoints.RegistryAddress> registriesOn(String host) {
        List<RmiEndpoints.RegistryAddress> out = new ArrayList<>();
        for (Process p : on(host)) {
            if (p instanceof Module m && !out.contains(registryOf(m))) {
                out.add(registryOf(m));
            }
        }
        return out;
    }
}
