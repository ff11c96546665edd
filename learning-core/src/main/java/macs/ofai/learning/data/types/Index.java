package macs.ofai.learning.data.types;

import java.io.Serializable;

/**
 * An index: an integer that names a category (a cluster, a place, an object class), compared by
 * equality only, never by magnitude ({@link macs.ofai.learning.comparison.ComparatorIndex}).
 *
 * @param value the index
 */
public record Index(int value) implements Serializable {

    /** Parses the form {@link #toString()} writes: the decimal integer. */
    public Index(String s) {
        this(parse(s));
    }

    private static int parse(String s) {
        try {
            return macs.ofai.learning.data.PlainNumbers.parseInt(s);
        } catch (NumberFormatException | NullPointerException e) {
            throw new IllegalArgumentException("not an Index: '" + s + "'");
        }
    }

    @Override
    public String toString() {
        return Integer.toString(value);
    }
}
