package macs.ofai.learning.esgm;

/**
 * An EntityFrame that cannot become a value of the learning architecture: unknown entity name,
 * missing, repeated or unexpected attribute, or an attribute of the wrong value kind. The message
 * names the frame and the attribute; the monitoring module adds the stream and position.
 */
public final class FrameConversionException extends Exception {

    public FrameConversionException(String message) {
        super(message);
    }
}
