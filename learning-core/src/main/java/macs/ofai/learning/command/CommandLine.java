package macs.ofai.learning.command;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.StringJoiner;
import java.util.regex.Pattern;

/**
 * A command's options and arguments declared once: the declaration parses the command line
 * (naming an unknown option, a missing value, a missing required option or a wrong count of
 * arguments) and writes the usage and the options' help, so that the parsing, the usage and the
 * README's tables cannot disagree. Every command of the project is declared so (issues 26, 29).
 *
 * <p>Options may come anywhere, each at most once; {@code --} ends them (what follows is
 * arguments only); {@code -h}/{@code --help} anywhere asks for the usage ({@link Parsed#help()}),
 * whatever else is given. Arguments are taken left to right: an optional one only where more words
 * are left than the arguments after it need (and where it has a form, only a word of that form), a
 * repeated one ({@code <folder>...}) as many as are left over.
 *
 * @param name      the command ("architecture status")
 * @param options   its options, in the order the usage lists them
 * @param arguments its positional arguments, in order
 */
public record CommandLine(String name, List<Option> options, List<Argument> arguments, List<List<String>> exclusive) {

    /** A command without options that exclude each other. */
    public CommandLine(String name, List<Option> options, List<Argument> arguments) {
        this(name, options, arguments, List.of());
    }

    public CommandLine {
        options = List.copyOf(options);
        arguments = List.copyOf(arguments);
        exclusive = exclusive.stream().map(List::copyOf).toList();
        for (List<String> group : exclusive) {
            for (String o : group) {
                if (options.stream().noneMatch(d -> d.name().equals(o))) {
                    throw new IllegalArgumentException(name + ": " + o + " of an exclusive group is not an option");
                }
            }
        }
        int repeated = 0;
        for (Argument a : arguments) {
            repeated += a.repeated() ? 1 : 0;
        }
        if (repeated > 1) {
            throw new IllegalArgumentException(name + ": more than one repeated argument");
        }
    }

    /**
     * A declaration from argument names: {@code "<x>"} one, {@code "[<x>]"} an optional one,
     * {@code "<x>..."} one or more, {@code "[<x>...]"} any number.
     */
    public static CommandLine of(String name, List<Option> options, List<String> arguments) {
        return new CommandLine(name, options, arguments.stream().map(Argument::parse).toList());
    }

    /**
     * This command, where at most one of the options {@code names} may be given (the usage shows
     * them as {@code [-r|-c]}; parsing names the two given).
     */
    public CommandLine exclusive(String... names) {
        List<List<String>> groups = new ArrayList<>(exclusive);
        groups.add(List.of(names));
        return new CommandLine(name, options, arguments, groups);
    }

    /**
     * One positional argument.
     *
     * @param name     as the usage shows it ("&lt;folder&gt;")
     * @param optional whether it may be left out
     * @param repeated whether it takes one word or more (any number where also optional)
     * @param check    the form an optional argument's word must have to be taken for it, or null
     * @param leading  whether the usage shows it before the options (a subject such as the
     *                 deployment file of {@code architecture up})
     */
    public record Argument(String name, boolean optional, boolean repeated, Pattern check, boolean leading) {
        /** A required argument. */
        public static Argument of(String name) {
            return new Argument(name, false, false, null, false);
        }

        /** Parses the notation of {@link CommandLine#of}. */
        public static Argument parse(String notation) {
            String n = notation.strip();
            boolean optional = n.startsWith("[") && n.endsWith("]");
            if (optional) {
                n = n.substring(1, n.length() - 1);
            }
            boolean repeated = n.endsWith("...");
            if (repeated) {
                n = n.substring(0, n.length() - 3);
            }
            return new Argument(n, optional, repeated, null, false);
        }

        /** An optional argument taken only where the word has the form {@code check}, shown before the options. */
        public static Argument leading(String name, String check) {
            return new Argument(name, true, false, Pattern.compile(check), true);
        }

        /** Whether each word of {@code w} could be this argument. */
        boolean accepts(String w) {
            return check == null || check.matcher(w).matches();
        }

        /** How many words it needs at least. */
        int least() {
            return optional ? 0 : 1;
        }

        String usage() {
            String s = name + (repeated ? "..." : "");
            return optional ? "[" + s + "]" : s;
        }
    }

    /**
     * One option.
     *
     * @param name     with its dashes ("--until")
     * @param alias    a short form ("-o"), or null
     * @param values   what its values are ("&lt;ApplicationSpace&gt;"; "X", "Y", "DEG" for one that
     *                 takes three words), empty for a flag
     * @param check    the form each value must have, or null for any
     * @param required whether the command cannot run without it
     * @param help     what it does, one line
     */
    public record Option(String name, String alias, List<String> values, Pattern check, boolean required, String help) {
        public Option {
            values = List.copyOf(values);
        }

        /** A flag (no value). */
        public static Option flag(String name, String help) {
            return new Option(name, null, List.of(), null, false, help);
        }

        /** An option with a value. */
        public static Option value(String name, String value, String help) {
            return new Option(name, null, List.of(value), null, false, help);
        }

        /** An option with a value of the form {@code check}. */
        public static Option value(String name, String value, String check, String help) {
            return new Option(name, null, List.of(value), Pattern.compile(check), false, help);
        }

        /** An option that takes several words ({@code --start X Y DEG}), each of the form {@code check} where not null. */
        public static Option values(String name, List<String> values, String check, String help) {
            return new Option(name, null, values, check == null ? null : Pattern.compile(check), false, help);
        }

        /** This option, required. */
        public Option asRequired() {
            return new Option(name, alias, values, check, true, help);
        }

        /** This option, with a short form too. */
        public Option alias(String shortForm) {
            return new Option(name, shortForm, values, check, required, help);
        }

        /** What the value words are, as the usage shows them ("X Y DEG"); "" for a flag. */
        public String value() {
            return String.join(" ", values);
        }

        boolean named(String word) {
            return name.equals(word) || word.equals(alias);
        }

        String usage() {
            String s = name + (values.isEmpty() ? "" : " " + value());
            return required ? s : "[" + s + "]";
        }

        String helpKey() {
            return (alias == null ? "" : alias + ", ") + name + (values.isEmpty() ? "" : " " + value());
        }
    }

    /** A command line that does not fit the declaration: the message names what. */
    public static final class UsageException extends Exception {
        private static final long serialVersionUID = 1L;

        public UsageException(String message) {
            super(message);
        }
    }

    /**
     * What was given.
     *
     * @param options   each option given, by its long name, with its value words (a flag: none)
     * @param arguments the argument words, in order
     * @param named     each declared argument's words, by its name (empty: an optional one left out)
     * @param help      whether {@code -h} or {@code --help} was given (then nothing else was checked)
     */
    public record Parsed(Map<String, List<String>> options, List<String> arguments, Map<String, List<String>> named,
            boolean help) {
        public Parsed {
            options = Map.copyOf(options);
            arguments = List.copyOf(arguments);
            named = Map.copyOf(named);
        }

        public boolean has(String option) {
            return options.containsKey(option);
        }

        /** The option's value (its words joined by a space where it takes several). */
        public Optional<String> value(String option) {
            List<String> v = options.get(option);
            return v == null ? Optional.empty() : Optional.of(String.join(" ", v));
        }

        /** The option's value words, empty where it is not given. */
        public List<String> values(String option) {
            return options.getOrDefault(option, List.of());
        }

        /** The declared argument {@code name}'s word, or empty where an optional one was left out. */
        public Optional<String> argument(String name) {
            List<String> w = named.getOrDefault(name, List.of());
            return w.isEmpty() ? Optional.empty() : Optional.of(w.get(0));
        }

        /** Every word of the repeated argument {@code name}. */
        public List<String> arguments(String name) {
            return named.getOrDefault(name, List.of());
        }
    }

    /**
     * Parses {@code args}.
     *
     * @throws UsageException naming the unknown option, the option without its value or with a value
     *         of the wrong form, the required option missing, or what is wrong with the arguments
     */
    public Parsed parse(List<String> args) throws UsageException {
        int end = args.indexOf("--");
        List<String> optionPart = end < 0 ? args : args.subList(0, end);
        if (optionPart.contains("-h") || optionPart.contains("--help")) {
            return new Parsed(Map.of(), List.of(), Map.of(), true);
        }
        Map<String, List<String>> given = new LinkedHashMap<>();
        List<String> positional = new ArrayList<>();
        boolean onlyArguments = false;
        for (int i = 0; i < args.size(); i++) {
            String a = args.get(i);
            if (!onlyArguments && a.equals("--")) {
                onlyArguments = true;
            } else if (!onlyArguments && a.startsWith("-") && a.length() > 1 && !isNumber(a)) {
                Option o = option(a).orElseThrow(() -> new UsageException(name + ": unknown option '" + a + "'"
                        + (options.isEmpty() ? " (it takes none)" : " (it takes "
                        + String.join(", ", options.stream().map(Option::name).toList()) + ")")));
                List<String> v = new ArrayList<>();
                for (String what : o.values()) {
                    if (++i >= args.size()) {
                        throw new UsageException(name + ": " + a + " needs " + o.value());
                    }
                    String w = args.get(i);
                    if (o.check() != null && !o.check().matcher(w).matches()) {
                        throw new UsageException(name + ": " + a + " needs " + o.value() + ", not '" + w + "'"
                                + (o.values().size() > 1 ? " for " + what : ""));
                    }
                    v.add(w);
                }
                if (given.put(o.name(), v) != null) {
                    throw new UsageException(name + ": " + a + " is given twice");
                }
            } else {
                positional.add(a);
            }
        }
        for (List<String> group : exclusive) {
            List<String> both = group.stream().filter(given::containsKey).toList();
            if (both.size() > 1) {
                throw new UsageException(name + ": " + String.join(" or ", both) + ", not both");
            }
        }
        for (Option o : options) {
            if (o.required() && !given.containsKey(o.name())) {
                throw new UsageException(name + ": " + o.name() + (o.values().isEmpty() ? "" : " " + o.value()) + " is missing");
            }
        }
        return new Parsed(given, positional, assign(positional), false);
    }

    /**
     * For a command's {@code main}: the parsed command line; where it asks for help, {@code usage}
     * on standard output and exit 0; where it does not fit, the error and {@code usage} on standard
     * error and exit 2 (the project's status for wrong usage).
     */
    public Parsed parseOrExit(String[] args, String usage) {
        Parsed p;
        try {
            p = parse(List.of(args));
        } catch (UsageException e) {
            System.err.println(e.getMessage() + "\n" + usage);
            System.exit(2);
            throw new IllegalStateException("not reached");
        }
        if (p.help()) {
            System.out.println(usage);
            System.exit(0);
        }
        return p;
    }

    /** The words of each argument (see the class comment). */
    private Map<String, List<String>> assign(List<String> words) throws UsageException {
        Map<String, List<String>> out = new LinkedHashMap<>();
        int next = 0;
        for (int k = 0; k < arguments.size(); k++) {
            Argument a = arguments.get(k);
            int after = 0;
            for (int j = k + 1; j < arguments.size(); j++) {
                after += arguments.get(j).least();
            }
            int left = words.size() - next;
            List<String> mine = new ArrayList<>();
            if (a.repeated()) {
                int take = left - after;
                for (int t = 0; t < take; t++) {
                    mine.add(words.get(next++));
                }
            } else if (!a.optional() || left > after && a.accepts(words.get(next))) {
                if (left > 0) {
                    mine.add(words.get(next++));
                }
            }
            if (mine.size() < a.least()) {
                throw new UsageException(name + " takes " + argumentsUsage() + (words.isEmpty() ? ""
                        : ", not " + words));
            }
            out.put(a.name(), mine);
        }
        if (next < words.size()) {
            throw new UsageException(name + " takes " + (arguments.isEmpty() ? "no arguments" : argumentsUsage())
                    + ", not " + words);
        }
        return out;
    }

    private String argumentsUsage() {
        return String.join(" ", arguments.stream().map(Argument::usage).toList());
    }

    /** A negative number is a value, not an option ({@code --start 2.0 6.0 -45}). */
    private static boolean isNumber(String w) {
        return w.matches("-[0-9.][0-9.eE+-]*");
    }

    private Optional<Option> option(String word) {
        return options.stream().filter(o -> o.named(word)).findFirst();
    }

    /** The usage line: name, leading arguments, options, arguments, wrapped at about 110 columns under the name. */
    public String usage(String prefix, String indent) {
        StringBuilder b = new StringBuilder(prefix).append(name);
        int column = b.length();
        List<String> parts = new ArrayList<>();
        arguments.stream().filter(Argument::leading).forEach(a -> parts.add(a.usage()));
        List<String> shown = new ArrayList<>();
        for (Option o : options) {
            if (shown.contains(o.name())) {
                continue;
            }
            List<String> group = exclusive.stream().filter(g -> g.contains(o.name())).findFirst().orElse(List.of());
            if (group.isEmpty()) {
                parts.add(o.usage());
                shown.add(o.name());
            } else {
                List<String> alternatives = new ArrayList<>();
                for (String n : group) {
                    Option a = option(n).orElseThrow();
                    alternatives.add(a.name() + (a.values().isEmpty() ? "" : " " + a.value()));
                    shown.add(n);
                }
                parts.add("[" + String.join("|", alternatives) + "]");
            }
        }
        arguments.stream().filter(a -> !a.leading()).forEach(a -> parts.add(a.usage()));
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

    /** The options' help, one per line: "  --until &lt;ApplicationSpace&gt;  waits for ...", each option once. */
    public static String help(List<CommandLine> commands) {
        Map<String, String> seen = new LinkedHashMap<>();
        for (CommandLine c : commands) {
            for (Option o : c.options()) {
                seen.putIfAbsent(o.helpKey(), o.help());
            }
        }
        int w = seen.keySet().stream().mapToInt(String::length).max().orElse(0);
        StringJoiner j = new StringJoiner("\n");
        seen.forEach((k, v) -> j.add(wrap("  " + k + " ".repeat(w - k.length() + 2), v)));
        return j.toString();
    }

    /** {@code head} then {@code text}, wrapped at about 110 columns, the further lines under the text's first. */
    private static String wrap(String head, String text) {
        StringBuilder b = new StringBuilder(head);
        String indent = " ".repeat(Math.min(head.length(), 40));
        int column = head.length();
        boolean first = true;
        for (String word : text.split(" ")) {
            if (!first && column + 1 + word.length() > 110) {
                b.append('\n').append(indent);
                column = indent.length();
            } else if (!first) {
                b.append(' ');
                column++;
            }
            b.append(word);
            column += word.length();
            first = false;
        }
        return b.toString();
    }

    int argumentIndex(String n) {
        for (int i = 0; i < arguments.size(); i++) {
            if (arguments.get(i).name().equals(n)) {
                return i;
            }
        }
        return -1;
    }
}
