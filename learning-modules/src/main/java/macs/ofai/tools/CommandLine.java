package macs.ofai.tools;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.StringJoiner;
import java.util.regex.Pattern;

/**
 * A command's options and arguments declared once: the declaration parses the command line
 * (naming an unknown option, a missing value or a wrong count of arguments) and writes the usage
 * text, so that the two cannot disagree.
 *
 * @param name        the command ("architecture status")
 * @param options     its options, in the order the usage lists them
 * @param arguments   the names of its positional arguments ("&lt;ApplicationSpace&gt;")
 */
public record CommandLine(String name, List<Option> options, List<String> arguments) {

    public CommandLine {
        options = List.copyOf(options);
        arguments = List.copyOf(arguments);
    }

    /**
     * One option.
     *
     * @param name  with its dashes ("--until")
     * @param value what its value is ("&lt;ApplicationSpace&gt;"), or null for a flag
     * @param check the form a value must have, or null for any
     * @param help  what it does, one line
     */
    public record Option(String name, String value, Pattern check, String help) {
        /** A flag (no value). */
        public static Option flag(String name, String help) {
            return new Option(name, null, null, help);
        }

        /** An option with a value. */
        public static Option value(String name, String value, String help) {
            return new Option(name, value, null, help);
        }

        /** An option with a value of the form {@code check}. */
        public static Option value(String name, String value, String check, String help) {
            return new Option(name, value, Pattern.compile(check), help);
        }

        String usage() {
            return "[" + name + (value == null ? "" : " " + value) + "]";
        }
    }

    /** A command line that does not fit the declaration: the message names what. */
    public static final class UsageException extends Exception {
        private static final long serialVersionUID = 1L;

        public UsageException(String message) {
            super(message);
        }
    }

    /** What was given: option values (flags map to ""), and the arguments. */
    public record Parsed(Map<String, String> options, List<String> arguments) {
        public boolean has(String option) {
            return options.containsKey(option);
        }

        public Optional<String> value(String option) {
            return Optional.ofNullable(options.get(option));
        }
    }

    /**
     * Parses {@code args}: options anywhere, each at most once, the rest the arguments.
     *
     * @throws UsageException naming the unknown option, the option without its value or with a value
     *         of the wrong form, or the count of arguments
     */
    public Parsed parse(List<String> args) throws UsageException {
        Map<String, String> given = new LinkedHashMap<>();
        List<String> positional = new ArrayList<>();
        for (int i = 0; i < args.size(); i++) {
            String a = args.get(i);
            if (a.startsWith("--") && a.length() > 2) {
                Option o = option(a).orElseThrow(() -> new UsageException(name + ": unknown option '" + a + "' (it takes "
                        + String.join(", ", options.stream().map(Option::name).toList()) + ")"));
                String v = "";
                if (o.value() != null) {
                    if (++i >= args.size()) {
                        throw new UsageException(name + ": " + a + " needs " + o.value());
                    }
                    v = args.get(i);
                    if (o.check() != null && !o.check().matcher(v).matches()) {
                        throw new UsageException(name + ": " + a + " needs " + o.value() + ", not '" + v + "'");
                    }
                }
                if (given.put(o.name(), v) != null) {
                    throw new UsageException(name + ": " + a + " is given twice");
                }
            } else {
                positional.add(a);
            }
        }
        if (positional.size() != arguments.size()) {
            throw new UsageException(name + " takes " + (arguments.isEmpty() ? "no arguments"
                    : String.join(" ", arguments)) + (positional.isEmpty() ? "" : ", not " + positional));
        }
        return new Parsed(given, List.copyOf(positional));
    }

    private Optional<Option> option(String n) {
        return options.stream().filter(o -> o.name().equals(n)).findFirst();
    }

    /** The usage line: name, options, arguments, wrapped at about 110 columns under the name. */
    public String usage(String prefix, String indent) {
        StringBuilder b = new StringBuilder(prefix).append(name);
        int column = b.length();
        List<String> parts = new ArrayList<>();
        options.forEach(o -> parts.add(o.usage()));
        parts.addAll(arguments);
        for (String p : parts) {
            if (column + 1 + p.length() > 110) {
                b.append('\n').append(indent);
                column = indent.length();
            } else {
                b.append(' ');
                column++;
            }
            b.append(p);
            column += p.length();
        }
        return b.toString();
    }

    /** The options' help, one per line: "  --until <ApplicationSpace>  waits for ...". */
    public static String help(List<CommandLine> commands) {
        Map<String, String> seen = new LinkedHashMap<>();
        for (CommandLine c : commands) {
            for (Option o : c.options()) {
                seen.putIfAbsent(o.name() + (o.value() == null ? "" : " " + o.value()), o.help());
            }
        }
        int w = seen.keySet().stream().mapToInt(String::length).max().orElse(0);
        StringJoiner j = new StringJoiner("\n");
        seen.forEach((k, v) -> j.add("  " + k + " ".repeat(w - k.length() + 2) + v));
        return j.toString();
    }
}
