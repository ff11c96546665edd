package macs.ofai.learning.parameters;

import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.function.Function;
import java.util.regex.Pattern;
import java.util.stream.Collectors;

import macs.ofai.learning.data.PlainNumbers;

/**
 * What a parameter's text must look like, and the value it stands for: integers and decimals as
 * plain ASCII decimal numbers (no hexadecimal, no {@code Infinity}, no Java suffixes such as
 * {@code 1d}, no overflowing literals such as {@code 1e400}), {@code true}/{@code false} in any
 * case, choices, paths relative to the config file, comma-separated lists.
 *
 * @param <T>         the value's type
 * @param description what the text must be, for documentation ("integer", "true or false")
 * @param parser      turns the stripped text into the value, or throws an exception from
 *                    {@link ParameterSource#error} naming the parameter
 * @param formatter   turns a value back into text, for documentation (defaults)
 */
public record ParameterType<T>(String description, Parser<T> parser, Function<T, String> formatter) {

    /** Turns the text of one parameter into its value. */
    @FunctionalInterface
    public interface Parser<T> {
        /**
         * Returns the value of {@code text} (stripped), given for parameter {@code name} in
         * {@code source}.
         *
         * @throws IllegalArgumentException from {@code source.error(name, …)} if the text is not
         *         of this type
         */
        T parse(String text, String name, ParameterSource source);
    }

    private static final Pattern INTEGER = Pattern.compile("[+-]?[0-9]+");

    public ParameterType {
        Objects.requireNonNull(description, "description");
        Objects.requireNonNull(parser, "parser");
        Objects.requireNonNull(formatter, "formatter");
    }

    /** A type whose values are written back with {@code toString}. */
    public static <T> ParameterType<T> of(String description, Parser<T> parser) {
        return new ParameterType<>(description, parser, String::valueOf);
    }

    /** Returns the value of {@code text} for parameter {@code name} of {@code source}. */
    public T parse(String text, String name, ParameterSource source) {
        return parser.parse(text, name, source);
    }

    /** Returns {@code value} as text. */
    public String format(T value) {
        return formatter.apply(value);
    }

    /** Non-empty text. */
    public static ParameterType<String> string() {
        return of("text", (t, n, s) -> {
            if (t.isEmpty()) {
                throw s.error(n, "must not be empty");
            }
            return t;
        });
    }

    /** A 32-bit integer, plain decimal digits ({@link PlainNumbers}, as in the stored files). */
    public static ParameterType<Integer> integer() {
        return of("integer", (t, n, s) -> {
            if (INTEGER.matcher(t).matches()) {
                try {
                    return PlainNumbers.parseInt(t);
                } catch (NumberFormatException e) {
                    throw s.error(n, "'" + t + "' is not an integer of at most 10 digits", e);
                }
            }
            throw s.error(n, "'" + t + "' is not an integer");
        });
    }

    /** A 64-bit integer, plain decimal digits ({@link PlainNumbers}). */
    public static ParameterType<Long> longInteger() {
        return of("integer", (t, n, s) -> {
            if (INTEGER.matcher(t).matches()) {
                try {
                    return PlainNumbers.parseLong(t);
                } catch (NumberFormatException e) {
                    throw s.error(n, "'" + t + "' is not an integer of at most 19 digits", e);
                }
            }
            throw s.error(n, "'" + t + "' is not an integer");
        });
    }

    /**
     * A finite decimal number ({@code 0.5}, {@code -3}, {@code 1e-4}): the plain decimals of
     * {@link PlainNumbers}, as in the stored files (no Infinity, NaN, hex, suffixes, {@code 1e400}).
     */
    public static ParameterType<Double> decimal() {
        return of("number", (t, n, s) -> {
            if (!PlainNumbers.isPlainDecimal(t)) {
                throw s.error(n, "'" + t + "' is not a number");
            }
            double d = PlainNumbers.parseDouble(t);
            if (Double.isNaN(d)) {
                throw s.error(n, "'" + t + "' is not a finite number");
            }
            return d;
        });
    }

    /** {@code true} or {@code false}, in any case. */
    public static ParameterType<Boolean> flag() {
        return of("true or false", (t, n, s) -> {
            if (t.equalsIgnoreCase("true")) {
                return true;
            }
            if (t.equalsIgnoreCase("false")) {
                return false;
            }
            throw s.error(n, "'" + t + "' is not true or false");
        });
    }

    /** One of {@code allowed} (any case), returned as written in {@code allowed}. */
    public static ParameterType<String> choice(String... allowed) {
        List<String> a = List.of(allowed);
        String list = String.join(", ", a);
        return of("one of " + list, (t, n, s) -> {
            for (String x : a) {
                if (x.equalsIgnoreCase(t)) {
                    return x;
                }
            }
            throw s.error(n, "'" + t + "' is not one of " + list);
        });
    }

    /** A constant of {@code type} by its name (any case). */
    public static <E extends Enum<E>> ParameterType<E> choice(Class<E> type) {
        E[] constants = type.getEnumConstants();
        String list = Arrays.stream(constants).map(Enum::name).collect(Collectors.joining(", "));
        return new ParameterType<>("one of " + list, (t, n, s) -> {
            for (E e : constants) {
                if (e.name().equalsIgnoreCase(t)) {
                    return e;
                }
            }
            throw s.error(n, "'" + t + "' is not one of " + list);
        }, Enum::name);
    }

    /** A path; a relative one is resolved against {@link ParameterSource#baseFolder()}. */
    public static ParameterType<Path> path() {
        return of("path (relative to the config file)", (t, n, s) -> {
            if (t.isEmpty() || t.indexOf('\0') >= 0) {
                throw s.error(n, "'" + t + "' is not a path");
            }
            try {
                Path p = Path.of(t);
                Path base = s.baseFolder();
                if (p.isAbsolute() || base == null) {
                    return p.toAbsolutePath().normalize();
                }
                return base.toAbsolutePath().resolve(p).normalize();
            } catch (InvalidPathException e) {
                throw s.error(n, "'" + t + "' is not a path", e);
            }
        });
    }

    /** Comma-separated items, each stripped; empty items are dropped. */
    public static ParameterType<List<String>> list() {
        return new ParameterType<>("comma-separated list", (t, n, s) -> {
            List<String> out = new ArrayList<>();
            for (String item : t.split(",")) {
                if (!item.isBlank()) {
                    out.add(item.strip());
                }
            }
            return List.copyOf(out);
        }, v -> String.join(", ", v));
    }
}
