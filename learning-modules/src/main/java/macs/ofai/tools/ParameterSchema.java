package macs.ofai.tools;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;

/**
 * The parameters a module class accepts: name, kind, whether required. A module declares one as
 * {@code public static final ParameterSchema PARAMETERS}; its constructor checks its
 * ParameterProvider against it first, and {@code ModuleManager -r} checks a config file against it
 * without creating the module. Unknown parameters are errors (a misspelt name would otherwise be
 * silently ignored).
 */
public final class ParameterSchema {

    /** What a parameter's value must look like. */
    public enum Kind {
        STRING, INT, POSITIVE_INT, LONG, DOUBLE, POSITIVE_DOUBLE, BOOLEAN, PATH, CHOICE,
        /** A fully qualified class name (only checked for form here; loading is the module's). */
        CLASS_NAME,
        /** {@code //host[:port]/ID}, whitespace- or comma-separated where several are allowed. */
        MODULE_URL
    }

    /** One parameter. */
    public record Spec(String name, Kind kind, boolean required, List<String> choices, String doc) {
    }

    private final Map<String, Spec> specs = new LinkedHashMap<>();
    /** Families of parameters named by a prefix and what follows it (e.g. {@code Threshold:…}). */
    private final Map<String, Spec> prefixes = new LinkedHashMap<>();
    private final List<Consumer<ParameterProvider>> rules = new ArrayList<>();

    /** Adds a required parameter. */
    public ParameterSchema required(String name, Kind kind, String doc) {
        specs.put(name, new Spec(name, kind, true, List.of(), doc));
        return this;
    }

    /** Adds an optional parameter. */
    public ParameterSchema optional(String name, Kind kind, String doc) {
        specs.put(name, new Spec(name, kind, false, List.of(), doc));
        return this;
    }

    /**
     * Adds an optional family of parameters whose names start with {@code prefix} (the rest of the
     * name is the module's to interpret), each a value of {@code kind}.
     */
    public ParameterSchema optionalPrefix(String prefix, Kind kind, String doc) {
        prefixes.put(prefix, new Spec(prefix + "…", kind, false, List.of(), doc));
        return this;
    }

    /** The names in {@code p} that belong to the family {@code prefix}. */
    public static List<String> namesWithPrefix(ParameterProvider p, String prefix) {
        List<String> out = new ArrayList<>();
        for (String n : p.names()) {
            if (n.startsWith(prefix)) {
                out.add(n);
            }
        }
        return out;
    }

    /** Adds a choice parameter. */
    public ParameterSchema choice(String name, boolean required, String doc, String... choices) {
        specs.put(name, new Spec(name, Kind.CHOICE, required, List.of(choices), doc));
        return this;
    }

    /** Adds a rule over several parameters (e.g. "ID, or all three reader parameters"). */
    public ParameterSchema rule(Consumer<ParameterProvider> rule) {
        rules.add(rule);
        return this;
    }

    public Map<String, Spec> specs() {
        return java.util.Collections.unmodifiableMap(specs);
    }

    /**
     * Checks {@code p}: every required parameter present, no unknown one, every value of its kind,
     * every rule.
     *
     * @throws ParameterException naming file, line and parameter of the first fault
     */
    public void check(ParameterProvider p) {
        for (String n : p.names()) {
            Spec family = null;
            for (Map.Entry<String, Spec> e : prefixes.entrySet()) {
                if (n.startsWith(e.getKey()) && n.length() > e.getKey().length()) {
                    family = e.getValue();
                }
            }
            if (family != null) {
                if (family.kind() == Kind.DOUBLE) {
                    p.getDouble(n);
                } else if (p.getString(n).isEmpty()) {
                    throw p.error(n, "must not be empty");
                }
                continue;
            }
            if (!specs.containsKey(n) && !ModuleParameters.RESERVED.contains(n)) {
                List<String> known = new ArrayList<>(specs.keySet());
                prefixes.values().forEach(f -> known.add(f.name()));
                throw p.error(n, "unknown parameter (this module accepts " + String.join(", ", known) + ")");
            }
        }
        for (Spec s : specs.values()) {
            if (!p.has(s.name())) {
                if (s.required()) {
                    p.getString(s.name()); // throws "missing"
                }
                continue;
            }
            switch (s.kind()) {
                case STRING -> {
                    if (p.getString(s.name()).isEmpty()) {
                        throw p.error(s.name(), "must not be empty");
                    }
                }
                case INT -> p.getInt(s.name());
                case POSITIVE_INT -> {
                    if (p.getInt(s.name()) < 1) {
                        throw p.error(s.name(), "'" + p.getString(s.name()) + "' is not a positive integer");
                    }
                }
                case LONG -> p.getLong(s.name());
                case DOUBLE -> p.getDouble(s.name());
                case POSITIVE_DOUBLE -> {
                    if (!(p.getDouble(s.name()) > 0)) {
                        throw p.error(s.name(), "'" + p.getString(s.name()) + "' is not a positive number");
                    }
                }
                case BOOLEAN -> p.getBoolean(s.name());
                case PATH -> p.getPath(s.name());
                case CHOICE -> p.getChoice(s.name(), s.choices().toArray(String[]::new));
                case CLASS_NAME -> {
                    String c = p.getString(s.name());
                    if (!c.matches("[A-Za-z_$][\\w$]*(\\.[A-Za-z_$][\\w$]*)*")) {
                        throw p.error(s.name(), "'" + c + "' is not a class name");
                    }
                    // a read test already refuses a class outside the admitted packages, or none at all
                    AdmittedClasses.load(c, Object.class, p, s.name());
                }
                case MODULE_URL -> moduleURLs(p, s.name());
            }
        }
        rules.forEach(r -> r.accept(p));
    }

    /** The URLs of a MODULE_URL parameter, each checked for form. */
    public static List<String> moduleURLs(ParameterProvider p, String name) {
        List<String> out = new ArrayList<>();
        for (String u : p.getString(name).split("[,\\s]+")) {
            if (u.isEmpty()) {
                continue;
            }
            if (!u.matches("(rmi:)?//[^/\\s]+/[^/]+")) {
                throw p.error(name, "'" + u + "' is not a module URL //host[:port]/ID");
            }
            out.add(u);
        }
        if (out.isEmpty()) {
            throw p.error(name, "names no module URL //host[:port]/ID");
        }
        return out;
    }

    @Override
    public String toString() {
        return "ParameterSchema" + Arrays.toString(specs.keySet().toArray());
    }
}
