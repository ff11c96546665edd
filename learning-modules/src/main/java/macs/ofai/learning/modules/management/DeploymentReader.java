package macs.ofai.learning.modules.management;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;

import org.xml.sax.Attributes;

/**
 * Reads a deployment file ({@code dtd/deployment.dtd}), validated like the LAModule files, and the
 * LAModule files it names (paths relative to the deployment file), and orders its processes so
 * that each starts after those it needs: the IDs of its {@code after} attribute, and for a module
 * every module of the deployment that one of its parameters names by URL ({@code //host/ID}).
 * File order decides between processes that do not depend on each other.
 *
 * <p>Every error names the file and line: of the deployment file, or of the LAModule file at fault.
 */
public final class DeploymentReader {

    static final String DTD_RESOURCE = "deployment.dtd";

    private DeploymentReader() {
    }

    /**
     * Reads {@code file} and the module files it names.
     *
     * @throws ModuleConfigException naming file and line of the first fault: an invalid file, a
     *         duplicate ID, an unknown host or {@code after} ID, a dependency cycle
     */
    public static Deployment read(Path file) throws ModuleConfigException {
        Handler h = new Handler(file);
        ValidatingHandler.parse(h);
        return h.result();
    }

    /** A Module or Program element as written, before its module file is read. */
    private record Element(String kind, int line, Map<String, String> attributes, List<String> args) {
    }

    private static final class Handler extends ValidatingHandler {
        private final StringBuilder text = new StringBuilder();
        private final Map<String, String> hosts = new LinkedHashMap<>();
        private final List<Element> elements = new ArrayList<>();
        private Map<String, String> root;
        private String description = "";
        private Element current;

        Handler(Path file) {
            super(file, "deployment file", "Deployment", DTD_RESOURCE);
        }

        @Override
        public void startElement(String uri, String localName, String qName, Attributes atts) {
            text.setLength(0);
            int line = locator.getLineNumber();
            Map<String, String> a = new LinkedHashMap<>();
            for (int i = 0; i < atts.getLength(); i++) {
                a.put(atts.getQName(i), atts.getValue(i).strip());
            }
            switch (qName) {
                case "Deployment" -> root = a;
                case "Host" -> {
                    if (hosts.put(a.get("name"), a.get("address")) != null) {
                        errors.add(at(line) + "host '" + a.get("name") + "' is declared twice");
                    }
                }
                case "Module", "Program" -> {
                    current = new Element(qName, line, a, new ArrayList<>());
                    elements.add(current);
                }
                default -> {
                    // Description, Arg: their text is taken at the end tag
                }
            }
        }

        @Override
        public void characters(char[] ch, int start, int length) {
            text.append(ch, start, length);
        }

        @Override
        public void endElement(String uri, String localName, String qName) {
            if (qName.equals("Arg") && current != null) {
                current.args().add(text.toString());
            } else if (qName.equals("Description")) {
                description = text.toString().strip();
            }
            text.setLength(0);
        }

        Deployment result() throws ModuleConfigException {
            Path dir = file.toAbsolutePath().getParent();
            String name = root.get("name");
            if (name.isEmpty() || !name.matches("[\\w.-]+")) {
                throw new ModuleConfigException(at(1) + "Deployment name '" + name
                        + "' must be letters, digits, '.', '-' or '_' (it names the state file)");
            }
            RmiEndpoints.RegistryAddress registry;
            try {
                registry = RmiEndpoints.RegistryAddress.parse(root.get("registry"));
            } catch (IllegalArgumentException e) {
                throw new ModuleConfigException(at(1) + "registry: " + e.getMessage(), e);
            }
            List<Deployment.Process> processes = new ArrayList<>();
            Map<String, Integer> lines = new HashMap<>();
            for (Element e : elements) {
                Deployment.Process p = process(e, dir);
                Integer before = lines.putIfAbsent(p.id(), e.line());
                if (before != null) {
                    throw new ModuleConfigException(at(e.line()) + "ID '" + p.id() + "' is already used on line "
                            + before);
                }
                if (p.host() != null && !hosts.containsKey(p.host())) {
                    throw new ModuleConfigException(at(e.line()) + "host '" + p.host() + "' is not declared (hosts: "
                            + hosts.keySet() + ")");
                }
                processes.add(p);
            }
            return new Deployment(file, name, description, dir.resolve(root.get("logs")).normalize(), registry, hosts,
                    order(processes));
        }

        private Deployment.Process process(Element e, Path dir) throws ModuleConfigException {
            Map<String, String> a = e.attributes();
            List<String> after = a.containsKey("after") && !a.get("after").isBlank()
                    ? List.of(a.get("after").split("\\s+")) : List.of();
            int restarts = number(e, "restarts", Deployment.DEFAULT_RESTARTS, 0, 1000);
            int wait = number(e, "wait", Deployment.DEFAULT_WAIT_SECONDS, 1, 86_400);
            String host = a.get("host");
            if (e.kind().equals("Module")) {
                ModuleConfig config = ModuleConfigReader.read(dir.resolve(a.get("config")).normalize());
                return new Deployment.Module(config, host, after, restarts, wait, e.line());
            }
            String id = a.get("id");
            if (id.isEmpty() || !id.matches("[\\w.-]+")) {
                throw new ModuleConfigException(at(e.line()) + "Program id '" + id
                        + "' must be letters, digits, '.', '-' or '_' (it names the log file)");
            }
            String main = a.get("main");
            if (!main.matches("[A-Za-z_$][\\w$]*(\\.[A-Za-z_$][\\w$]*)*")) {
                throw new ModuleConfigException(at(e.line()) + "main '" + main + "' is not a class name");
            }
            String ready = a.get("ready");
            if (ready != null && !(ready.matches("port:\\d{1,5}") || ready.startsWith("log:") && ready.length() > 4)) {
                throw new ModuleConfigException(at(e.line()) + "ready '" + ready + "' is neither port:N nor log:TEXT");
            }
            return new Deployment.Program(id, main, e.args(), ready, host, after, restarts, wait, e.line());
        }

        private int number(Element e, String attribute, int fallback, int min, int max) throws ModuleConfigException {
            String v = e.attributes().get(attribute);
            if (v == null) {
                return fallback;
            }
            try {
                int n = macs.ofai.learning.data.PlainNumbers.parseInt(v);
                if (n >= min && n <= max) {
                    return n;
                }
            } catch (NumberFormatException x) {
                // below
            }
            throw new ModuleConfigException(at(e.line()) + attribute + " '" + v + "' is not a whole number in " + min
                    + ".." + max);
        }

        /** The processes in an order where each comes after what it needs; file order otherwise. */
        private List<Deployment.Process> order(List<Deployment.Process> processes) throws ModuleConfigException {
            Map<String, Deployment.Process> byId = new LinkedHashMap<>();
            processes.forEach(p -> byId.put(p.id(), p));
            Map<String, Set<String>> needs = new LinkedHashMap<>();
            for (Deployment.Process p : processes) {
                Set<String> n = new LinkedHashSet<>();
                for (String a : p.after()) {
                    if (!byId.containsKey(a)) {
                        throw new ModuleConfigException(at(p.line()) + "after '" + a + "': no process of that ID in "
                                + byId.keySet());
                    }
                    n.add(a);
                }
                if (p instanceof Deployment.Module m) {
                    for (String id : namedModules(m.config())) {
                        if (byId.containsKey(id) && !id.equals(p.id())) {
                            n.add(id);
                        }
                    }
                }
                needs.put(p.id(), n);
            }
            List<Deployment.Process> out = new ArrayList<>();
            Set<String> placed = new LinkedHashSet<>();
            while (out.size() < processes.size()) {
                Deployment.Process next = null;
                for (Deployment.Process p : processes) {
                    if (!placed.contains(p.id()) && placed.containsAll(needs.get(p.id()))) {
                        next = p;
                        break;
                    }
                }
                if (next == null) {
                    List<String> left = new ArrayList<>(byId.keySet());
                    left.removeAll(placed);
                    Deployment.Process first = byId.get(left.get(0));
                    throw new ModuleConfigException(at(first.line()) + "the processes " + left
                            + " wait for each other (a cycle of after attributes and module URLs)");
                }
                placed.add(next.id());
                out.add(next);
            }
            return out;
        }
    }

    /** The IDs of the modules that {@code config}'s parameters name by URL. */
    static Set<String> namedModules(ModuleConfig config) {
        Set<String> out = new LinkedHashSet<>();
        for (String name : config.parameters().names()) {
            String v = config.parameters().value(name).orElse("");
            for (String token : v.split("[,\\s]+")) {
                if (token.startsWith("//") || token.startsWith("rmi://")) {
                    try {
                        out.add(RmiEndpoints.ModuleURL.parse(token).id());
                    } catch (IllegalArgumentException e) {
                        // not a URL: the module's own check reports it
                    }
                }
            }
        }
        return out;
    }
}
