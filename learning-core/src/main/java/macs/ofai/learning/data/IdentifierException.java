package macs.ofai.learning.data;

import java.io.Serial;

/**
 * An ID that breaks the rules of {@link Identifiers}: blank, too long, holding a control or
 * bidirectional formatting character, not in NFC where it cannot be normalised, or differing from
 * another ID of its container only in case. The message names the ID (with refused characters
 * shown as {@code \}{@code uXXXX}) and what holds it.
 */
public class IdentifierException extends IllegalArgumentException {
    @Serial
    private static final long serialVersionUID = 1L;

    public IdentifierException(String message) {
        super(message);
    }
}
