package macs.ofai.learning.modules.management;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import macs.ofai.tools.Json;

/**
 * What a running supervisor says of itself in its state file ({@code var/run/<deployment>.json}):
 * its process, where it runs, and each child it supervises. Written by the supervisor whole
 * ({@link macs.ofai.learning.io.AtomicFile}), read by {@code down} and {@code status}. The file is
 * JSON (the fields below by name); a file that does not read as one is no state.
 *
 * @param deployment the deployment file
 * @param name       the deployment's name
 * @param pid        the supervisor's process
 * @param host       the deployment's host it runs, or null (all on this machine)
 * @param registry   the deployment's registry
 * @param started    when it started (ISO 8601)
 * @param children   the processes it supervises, in start order
 */
public record SupervisorState(String deployment, String name, long pid, String host, String registry, String started,
        List<Child> children) {

    public SupervisorState {
        children = List.copyOf(children);
    }

    /**
     * One supervised process.
     *
     * @param id       its ID in the deployment
     * @param kind     a module's type, "program &lt;main&gt;" or "registry at …"
     * @param pid      its process, or null while none runs
     * @param state    starting, up, restarting, finished, failed, stopped …
     * @param restarts how often it was restarted
     * @param lastExit its last exit status, or null
     * @param log      its log file
     */
    public record Child(String id, String kind, Long pid, String state, long restarts, Integer lastExit, String log) {
        /** Whether its process is alive now. */
        public boolean alive() {
            return pid != null && ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false);
        }
    }

    /** Whether the supervisor's process is alive now. */
    public boolean alive() {
        return ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false);
    }

    /** The child of ID {@code id}, if it is supervised. */
    public Optional<Child> child(String id) {
        return children.stream().filter(c -> c.id().equals(id)).findFirst();
    }

    /** The JSON text of the state file. */
    public String json() {
        Map<String, Object> s = new LinkedHashMap<>();
        s.put("deployment", deployment);
        s.put("name", name);
        s.put("pid", pid);
        s.put("host", host);
        s.put("registry", registry);
        s.put("started", started);
        List<Object> list = new ArrayList<>();
        for (Child c : children) {
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("id", c.id());
            m.put("kind", c.kind());
            m.put("pid", c.pid());
            m.put("state", c.state());
            m.put("restarts", c.restarts());
            m.put("lastExit", c.lastExit());
            m.put("log", c.log());
            list.add(m);
        }
        s.put("processes", list);
        return Json.write(s);
    }

    /** The state in {@code file}, or empty where there is none or it does not read as one. */
    public static Optional<SupervisorState> read(Path file) {
        try {
            return Optional.of(parse(Files.readString(file, StandardCharsets.UTF_8)));
        } catch (IOException | IllegalArgumentException e) {
            return Optional.empty();
        }
    }

    /**
     * The state of a state file's text.
     *
     * @throws IllegalArgumentException where it is not JSON, or a field is missing or of another type
     */
    public static SupervisorState parse(String text) {
        if (!(Json.parse(text) instanceof Map<?, ?> s)) {
            throw new IllegalArgumentException("a state file holds one JSON object");
        }
        List<Child> children = new ArrayList<>();
        if (s.get("processes") instanceof List<?> l) {
            for (Object o : l) {
                if (!(o instanceof Map<?, ?> m)) {
                    throw new IllegalArgumentException("a process is not an object");
                }
                children.add(new Child(string(m, "id", true), string(m, "kind", false), number(m, "pid"),
                        string(m, "state", false), Optional.ofNullable(number(m, "restarts")).orElse(0L),
                        Optional.ofNullable(number(m, "lastExit")).map(Long::intValue).orElse(null),
                        string(m, "log", false)));
            }
        }
        Long pid = number(s, "pid");
        if (pid == null) {
            throw new IllegalArgumentException("no pid");
        }
        return new SupervisorState(string(s, "deployment", false), string(s, "name", false), pid, string(s, "host", false),
                string(s, "registry", false), string(s, "started", false), children);
    }

    private static String string(Map<?, ?> m, String key, boolean required) {
        Object v = m.get(key);
        if (v == null && !required) {
            return null;
        }
        if (!(v instanceof String s)) {
            throw new IllegalArgumentException(key + " is not a string");
        }
        return s;
    }

    private static Long number(Map<?, ?> m, String key) {
        Object v = m.get(key);
        if (v == null) {
            return null;
        }
        if (!(v instanceof Long l)) {
            throw new IllegalArgumentException(key + " is not a whole number");
        }
        return l;
    }
}
