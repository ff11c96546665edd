package macs.ofai.learning.data.internal;

import java.io.IOException;
import java.io.InvalidObjectException;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.io.Serial;
import java.io.Serializable;
import java.lang.reflect.Array;
import java.util.Arrays;

/**
 * An array in the serial form of the learning architecture's objects: its length, then its
 * elements in chunks of at most {@link #CHUNK}, so that a reader allocates memory as the elements
 * arrive and never on the word of a length field (a stream that claims a million doubles and then
 * stops costs the reader one chunk, not 8 MB). Classes whose arrays may be long serialise them
 * through this holder (a serial proxy of theirs holds one per array).
 *
 * <p>Reading checks the element type, the length against the maximum the holder's reader names
 * ({@link #get(Class, int)}), and that every chunk has the announced size.
 */
public final class ChunkedArray implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** The most elements of one chunk. */
    public static final int CHUNK = 8192;

    private transient Object array;

    private ChunkedArray(Object array) {
        this.array = array;
    }

    /** A holder of {@code array} (a primitive or object array; not copied). */
    public static ChunkedArray of(Object array) {
        if (array == null || !array.getClass().isArray()) {
            throw new IllegalArgumentException("not an array: " + array);
        }
        return new ChunkedArray(array);
    }

    /**
     * The array, which must be of {@code type} and hold at most {@code max} elements.
     *
     * @throws InvalidObjectException otherwise
     */
    public <A> A get(Class<A> type, int max) throws InvalidObjectException {
        if (!type.isInstance(array)) {
            throw new InvalidObjectException("a " + type.getSimpleName() + " was expected, the stream holds "
                    + (array == null ? "none" : array.getClass().getSimpleName()));
        }
        int n = Array.getLength(array);
        if (n > max) {
            throw new InvalidObjectException("an array of " + n + " elements where at most " + max + " are allowed");
        }
        return type.cast(array);
    }

    @Serial
    private void writeObject(ObjectOutputStream out) throws IOException {
        out.defaultWriteObject();
        int n = Array.getLength(array);
        out.writeObject(array.getClass().getComponentType().isPrimitive()
                ? array.getClass().getComponentType().getName() : "object");
        out.writeInt(n);
        for (int from = 0; from < n; from += CHUNK) {
            out.writeUnshared(copy(array, from, Math.min(n, from + CHUNK)));
        }
    }

    private static Object copy(Object a, int from, int to) {
        return switch (a) {
            case long[] l -> Arrays.copyOfRange(l, from, to);
            case double[] d -> Arrays.copyOfRange(d, from, to);
            case int[] i -> Arrays.copyOfRange(i, from, to);
            case Object[] o -> Arrays.copyOfRange(o, from, to, Object[].class);
            default -> throw new IllegalArgumentException("arrays of " + a.getClass().getComponentType()
                    + " are not chunked");
        };
    }

    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        Object kind = in.readObject();
        int n = in.readInt();
        if (n < 0) {
            throw new InvalidObjectException("negative array length " + n);
        }
        Class<?> chunkType = switch (String.valueOf(kind)) {
            case "long" -> long[].class;
            case "double" -> double[].class;
            case "int" -> int[].class;
            case "object" -> Object[].class;
            default -> throw new InvalidObjectException("unknown chunked array kind " + kind);
        };
        Object out = Array.newInstance(chunkType.getComponentType(), Math.min(n, CHUNK));
        for (int from = 0; from < n; ) {
            int len = Math.min(CHUNK, n - from);
            Object chunk = in.readUnshared();
            if (!chunkType.isInstance(chunk) || Array.getLength(chunk) != len) {
                throw new InvalidObjectException("a chunk of " + len + " elements was expected at " + from);
            }
            if (from + len > Array.getLength(out)) {
                int c = (int) Math.min(n, Math.max(2L * Array.getLength(out), from + len));
                Object grown = Array.newInstance(chunkType.getComponentType(), c);
                System.arraycopy(out, 0, grown, 0, from);
                out = grown;
            }
            System.arraycopy(chunk, 0, out, from, len);
            from += len;
        }
        array = out;
    }
}
