#pragma once

#include <QAbstractItemModel>

#include <memory>
#include <vector>

namespace sinergia::scene {
class Scene;
}

namespace sinergia::widgets {

/// The scene as a tree: robots (links, joints), obstacles, objects, tasks. Qt::UserRole gives
/// the name to highlight in the 3-D view ("robot", "robot/link" or the body's name).
class SceneTreeModel : public QAbstractItemModel {
    Q_OBJECT
public:
    explicit SceneTreeModel(QObject* parent = nullptr);
    ~SceneTreeModel() override;

    void setScene(const scene::Scene* scene);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    struct Node {
        QString name, detail, key;
        Node* parent = nullptr;
        int row = 0;
        std::vector<std::unique_ptr<Node>> children;
        Node* add(const QString& name, const QString& detail, const QString& key);
    };
    Node* nodeOf(const QModelIndex& index) const;
    std::unique_ptr<Node> m_root;
};

}  // namespace sinergia::widgets
