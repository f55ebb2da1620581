#pragma once

#include <QByteArray>
#include <QString>

namespace marionette {

/// File-level MS3D state that has no other home in the document, kept for a faithful rewrite.
struct Ms3dModelInfo
{
    /// Header version read (3 or 4); files are always written as 4. Describes the source file,
    /// not the content (left out of Document::fingerprint()).
    int version = 4;
    /// Model extra block (MilkShape 1.8.2+): editor joint size, transparency mode (kept as the
    /// exact integer: two official sources number it differently), alpha reference. A file
    /// without the block reads as the MilkShape viewer's defaults, which are written back.
    float jointSize = 1.0f;
    int transparencyMode = 0;
    float alphaRef = 0.5f;
    /// The user's own model comment (Marionette's data block, when present, is stripped out).
    QString modelComment;
    bool hasModelComment = false;
    /// Vertex-extra sub-version the file had (1..3), 0 if none; describes the source file.
    int vertexExtraSubVersion = 0;
    /// How many of the four optional 1.8 blocks (comments, vertex extra, joint extra, model
    /// extra; they are positional) the file had. Saving writes as many, or more when the content
    /// needs a later one, so a file from an older MilkShape keeps its layout. 4 for content that
    /// did not come from an MS3D file. Describes the source file.
    int optionalBlocks = 4;

    friend bool operator==(const Ms3dModelInfo &, const Ms3dModelInfo &) = default;
};

} // namespace marionette
